<?xml version="1.0" encoding="UTF-8"?>
<painting version="1" width="320" height="240" image="painting.png">
  <atlas id="0" file="strokes-0.png"/>
  <stroke id="0" atlas="0" sx="31" sy="275" w="27" h="26" x="140" y="0" layer="0" colour="#927056" size="16.78">
    <point x="151.5" y="14.5" pressure="0.91"/>
    <point x="155.61" y="7.18" pressure="0.91"/>
  </stroke>
  <stroke id="1" atlas="0" sx="809" sy="275" w="18" h="23" x="302" y="53" layer="0" colour="#826C62" size="16.78">
    <point x="313.5" y="64.5" pressure="1.0"/>
  </stroke>
  <stroke id="2" atlas="0" sx="1659" sy="0" w="21" h="54" x="0" y="18" layer="0" colour="#A0816B" size="16.78">
    <point x="6.5" y="60.5" pressure="0.79"/>
    <point x="9.22" y="52.56" pressure="0.94"/>
    <point x="4.68" y="45.5" pressure="1.0"/>
    <point x="4.18" y="37.13" pressure="0.94"/>
    <point x="2.28" y="28.96" pressure="0.79"/>
  </stroke>
  <stroke id="3" atlas="0" sx="699" sy="195" w="64" h="39" x="49" y="30" layer="0" colour="#997051" size="16.78">
    <point x="101.5" y="53.5" pressure="0.77"/>
    <point x="93.83" y="50.09" pressure="0.89"/>
    <point x="85.64" y="48.29" pressure="0.97"/>
    <point x="79.81" y="42.25" pressure="1.0"/>
    <point x="73.01" y="47.17" pressure="0.97"/>
    <point x="66.42" y="52.36" pressure="0.89"/>
    <point x="60.49" y="58.3" pressure="0.77"/>
  </stroke>
  <stroke id="4" atlas="0" sx="812" sy="195" w="46" h="39" x="263" y="65" layer="0" colour="#A38E79" size="16.78">
    <point x="274.5" y="89.5" pressure="0.79"/>
    <point x="282.66" y="91.44" pressure="0.94"/>
    <point x="291.05" y="91.5" pressure="1.0"/>
    <point x="295.29" y="84.26" pressure="0.94"/>
    <point x="297.58" y="76.19" pressure="0.79"/>
  </stroke>
  <stroke id="5" atlas="0" sx="1906" sy="275" w="23" h="17" x="268" y="0" layer="0" colour="#A17371" size="16.78">
    <point x="279.5" y="5.5" pressure="1.0"/>
  </stroke>
  <stroke id="6" atlas="0" sx="764" sy="195" w="47" h="39" x="255" y="0" layer="0" colour="#A06C5C" size="16.78">
    <point x="266.5" y="27.5" pressure="0.79"/>
    <point x="274.62" y="25.39" pressure="0.94"/>
    <point x="281.1" y="20.06" pressure="1.0"/>
    <point x="286.0" y="13.25" pressure="0.94"/>
    <point x="290.68" y="6.29" pressure="0.79"/>
  </stroke>
  <stroke id="7" atlas="0" sx="1726" sy="143" w="37" h="44" x="90" y="146" layer="0" colour="#A87546" size="16.78">
    <point x="115.5" y="178.5" pressure="0.79"/>
    <point x="111.83" y="170.95" pressure="0.94"/>
    <point x="115.48" y="163.4" pressure="1.0"/>
    <point x="109.09" y="157.96" pressure="0.94"/>
    <point x="100.74" y="158.76" pressure="0.79"/>
  </stroke>
  <stroke id="8" atlas="0" sx="0" sy="143" w="30" h="51" x="290" y="189" layer="0" colour="#AB948B" size="16.78">
    <point x="314.5" y="200.5" pressure="0.78"/>
    <point x="310.88" y="208.07" pressure="0.91"/>
    <point x="305.99" y="214.89" pressure="0.99"/>
    <point x="302.05" y="222.29" pressure="0.99"/>
    <point x="307.33" y="228.81" pressure="0.91"/>
    <point x="314.15" y="233.7" pressure="0.78"/>
  </stroke>
  <stroke id="9" atlas="0" sx="31" sy="143" w="30" h="51" x="109" y="19" layer="0" colour="#815B3E" size="16.78">
    <point x="127.5" y="30.5" pressure="0.79"/>
    <point x="123.95" y="38.1" pressure="0.94"/>
    <point x="126.93" y="45.94" pressure="1.0"/>
    <point x="126.9" y="54.33" pressure="0.94"/>
    <point x="119.98" y="59.08" pressure="0.79"/>
  </stroke>
  <stroke id="10" atlas="0" sx="1837" sy="143" w="33" h="44" x="133" y="44" layer="0" colour="#86552C" size="16.78">
    <point x="154.5" y="55.5" pressure="0.79"/>
    <point x="152.83" y="63.72" pressure="0.94"/>
    <point x="145.04" y="66.83" pressure="1.0"/>
    <point x="145.92" y="75.18" pressure="0.94"/>
    <point x="154.02" y="77.36" pressure="0.79"/>
  </stroke>
  <stroke id="11" atlas="0" sx="660" sy="195" w="38" h="40" x="62" y="121" layer="0" colour="#8B5A36" size="16.78">
    <point x="77.5" y="132.5" pressure="0.79"/>
    <point x="85.05" y="136.17" pressure="0.94"/>
    <point x="87.86" y="144.07" pressure="1.0"/>
    <point x="81.55" y="149.6" pressure="0.94"/>
    <point x="73.18" y="149.02" pressure="0.79"/>
  </stroke>
  <stroke id="12" atlas="0" sx="1905" sy="0" w="33" h="52" x="174" y="74" layer="0" colour="#A47E5F" size="16.78">
    <point x="185.5" y="85.5" pressure="0.79"/>
    <point x="192.85" y="89.54" pressure="0.94"/>
    <point x="193.85" y="97.87" pressure="1.0"/>
    <point x="194.65" y="106.23" pressure="0.94"/>
    <point x="195.83" y="114.53" pressure="0.79"/>
  </stroke>
  <stroke id="13" atlas="0" sx="978" sy="143" w="42" h="47" x="81" y="8" layer="0" colour="#876246" size="16.78">
    <point x="111.5" y="19.5" pressure="0.79"/>
    <point x="109.68" y="27.69" pressure="0.94"/>
    <point x="104.16" y="34.0" pressure="1.0"/>
    <point x="96.41" y="37.22" pressure="0.94"/>
    <point x="91.93" y="44.32" pressure="0.79"/>
  </stroke>
  <stroke id="14" atlas="0" sx="1147" sy="0" w="57" h="58" x="210" y="94" layer="0" colour="#8B6041" size="16.78">
    <point x="256.5" y="104.5" pressure="0.76"/>
    <point x="251.28" y="111.07" pressure="0.87"/>
    <point x="248.1" y="118.83" pressure="0.95"/>
    <point x="249.53" y="127.1" pressure="0.99"/>
    <point x="244.76" y="134.0" pressure="0.99"/>
    <point x="237.01" y="137.22" pressure="0.95"/>
    <point x="229.48" y="140.92" pressure="0.87"/>
    <point x="221.13" y="140.09" pressure="0.76"/>
  </stroke>
  <stroke id="15" atlas="0" sx="1834" sy="0" w="35" h="52" x="136" y="50" layer="0" colour="#A17045" size="16.78">
    <point x="159.5" y="61.5" pressure="0.79"/>
    <point x="156.98" y="69.5" pressure="0.94"/>
    <point x="154.42" y="77.49" pressure="1.0"/>
    <point x="148.1" y="83.01" pressure="0.94"/>
    <point x="152.01" y="90.43" pressure="0.79"/>
  </stroke>
  <stroke id="16" atlas="0" sx="1727" sy="0" w="34" h="53" x="217" y="175" layer="0" colour="#9D7E62" size="16.78">
    <point x="239.5" y="186.5" pressure="0.79"/>
    <point x="233.94" y="192.78" pressure="0.94"/>
    <point x="229.32" y="199.78" pressure="1.0"/>
    <point x="228.54" y="208.14" pressure="0.94"/>
    <point x="227.88" y="216.5" pressure="0.79"/>
  </stroke>
  <stroke id="17" atlas="0" sx="915" sy="275" w="12" h="23" x="308" y="207" layer="0" colour="#B8A19B" size="16.78">
    <point x="319.5" y="218.5" pressure="1.0"/>
  </stroke>
  <stroke id="18" atlas="0" sx="883" sy="275" w="15" h="23" x="0" y="211" layer="0" colour="#8E6648" size="16.78">
    <point x="3.5" y="222.5" pressure="1.0"/>
  </stroke>
  <stroke id="19" atlas="0" sx="477" sy="195" w="49" h="40" x="51" y="17" layer="0" colour="#8B6242" size="16.78">
    <point x="88.5" y="28.5" pressure="0.79"/>
    <point x="81.83" y="33.59" pressure="0.94"/>
    <point x="74.79" y="38.15" pressure="1.0"/>
    <point x="66.4" y="38.25" pressure="0.94"/>
    <point x="62.47" y="45.67" pressure="0.79"/>
  </stroke>
  <stroke id="20" atlas="0" sx="929" sy="0" w="60" h="60" x="78" y="61" layer="0" colour="#554521" size="16.78">
    <point x="127.5" y="98.5" pressure="0.74"/>
    <point x="122.84" y="105.48" pressure="0.81"/>
    <point x="115.29" y="109.13" pressure="0.87"/>
    <point x="110.22" y="102.44" pressure="0.92"/>
    <point x="105.13" y="95.77" pressure="0.97"/>
    <point x="105.05" y="87.38" pressure="0.99"/>
    <point x="107.96" y="79.52" pressure="1.0"/>
    <point x="102.27" y="73.34" pressure="0.99"/>
    <point x="95.57" y="78.38" pressure="0.97"/>
    <point x="89.65" y="84.33" pressure="0.92"/>
    <point x="93.14" y="91.95" pressure="0.87"/>
    <point x="92.87" y="100.34" pressure="0.81"/>
    <point x="97.12" y="107.57" pressure="0.74"/>
  </stroke>
  <stroke id="21" atlas="0" sx="1930" sy="275" w="23" h="17" x="288" y="223" layer="0" colour="#6B5349" size="16.78">
    <point x="299.5" y="234.5" pressure="1.0"/>
  </stroke>
  <stroke id="22" atlas="0" sx="394" sy="239" w="50" h="34" x="71" y="145" layer="0" colour="#AF815A" size="16.78">
    <point x="109.5" y="167.5" pressure="0.79"/>
    <point x="107.28" y="159.41" pressure="0.94"/>
    <point x="98.89" y="159.33" pressure="1.0"/>
    <point x="90.52" y="158.73" pressure="0.94"/>
    <point x="82.54" y="156.14" pressure="0.79"/>
  </stroke>
  <stroke id="23" atlas="0" sx="482" sy="0" w="74" h="78" x="137" y="4" layer="0" colour="#8F6544" size="16.78">
    <point x="200.5" y="56.5" pressure="0.74"/>
    <point x="196.34" y="63.79" pressure="0.81"/>
    <point x="190.14" y="69.44" pressure="0.87"/>
    <point x="181.75" y="69.5" pressure="0.92"/>
    <point x="174.53" y="65.23" pressure="0.97"/>
    <point x="171.78" y="57.31" pressure="0.99"/>
    <point x="169.86" y="49.14" pressure="1.0"/>
    <point x="164.05" y="43.09" pressure="0.99"/>
    <point x="165.48" y="34.82" pressure="0.97"/>
    <point x="157.24" y="33.24" pressure="0.92"/>
    <point x="149.01" y="31.59" pressure="0.87"/>
    <point x="149.83" y="23.24" pressure="0.81"/>
    <point x="151.61" y="15.04" pressure="0.74"/>
  </stroke>
  <stroke id="24" atlas="0" sx="711" sy="302" w="23" h="12" x="16" y="0" layer="0" colour="#915C46" size="16.78">
    <point x="27.5" y="0.5" pressure="1.0"/>
  </stroke>
  <stroke id="25" atlas="0" sx="1052" sy="0" w="94" h="59" x="114" y="181" layer="0" colour="#722B10" size="16.78">
    <point x="189.5" y="191.5" pressure="0.73"/>
    <point x="196.06" y="196.74" pressure="0.79"/>
    <point x="196.4" y="205.12" pressure="0.84"/>
    <point x="191.8" y="212.14" pressure="0.89"/>
    <point x="186.92" y="218.96" pressure="0.93"/>
    <point x="179.78" y="223.36" pressure="0.96"/>
    <point x="171.75" y="220.92" pressure="0.99"/>
    <point x="164.24" y="224.65" pressure="1.0"/>
    <point x="160.44" y="232.13" pressure="1.0"/>
    <point x="152.59" y="229.15" pressure="0.99"/>
    <point x="144.55" y="226.77" pressure="0.96"/>
    <point x="137.36" y="222.44" pressure="0.93"/>
    <point x="132.48" y="215.62" pressure="0.89"/>
    <point x="132.09" y="207.24" pressure="0.84"/>
    <point x="126.1" y="201.36" pressure="0.79"/>
    <point x="124.68" y="193.09" pressure="0.73"/>
  </stroke>
  <stroke id="26" atlas="0" sx="859" sy="195" w="46" h="39" x="11" y="18" layer="0" colour="#987457" size="16.78">
    <point x="45.5" y="45.5" pressure="0.79"/>
    <point x="38.71" y="40.57" pressure="0.94"/>
    <point x="37.47" y="32.27" pressure="1.0"/>
    <point x="29.45" y="29.78" pressure="0.94"/>
    <point x="22.53" y="34.52" pressure="0.79"/>
  </stroke>
  <stroke id="27" atlas="0" sx="1725" sy="239" w="55" h="27" x="133" y="201" layer="0" colour="#996E54" size="16.78">
    <point x="144.5" y="212.5" pressure="0.79"/>
    <point x="152.34" y="215.5" pressure="0.94"/>
    <point x="160.72" y="215.69" pressure="1.0"/>
    <point x="169.1" y="215.13" pressure="0.94"/>
    <point x="177.38" y="213.78" pressure="0.79"/>
  </stroke>
  <stroke id="28" atlas="0" sx="1629" sy="143" w="48" h="44" x="12" y="53" layer="0" colour="#734D31" size="16.78">
    <point x="23.5" y="85.5" pressure="0.79"/>
    <point x="29.85" y="80.01" pressure="0.94"/>
    <point x="36.96" y="75.56" pressure="1.0"/>
    <point x="41.84" y="68.73" pressure="0.94"/>
    <point x="48.95" y="64.29" pressure="0.79"/>
  </stroke>
  <stroke id="29" atlas="0" sx="503" sy="143" w="31" h="50" x="237" y="145" layer="0" colour="#907259" size="16.78">
    <point x="254.5" y="183.5" pressure="0.79"/>
    <point x="255.89" y="175.23" pressure="0.94"/>
    <point x="248.73" y="170.86" pressure="1.0"/>
    <point x="252.26" y="163.24" pressure="0.94"/>
    <point x="256.02" y="155.75" pressure="0.79"/>
  </stroke>
  <stroke id="30" atlas="0" sx="1781" sy="239" w="55" h="27" x="259" y="137" layer="0" colour="#7A6053" size="16.78">
    <point x="302.5" y="150.5" pressure="0.79"/>
    <point x="294.12" y="150.03" pressure="0.94"/>
    <point x="285.8" y="149.0" pressure="1.0"/>
    <point x="278.12" y="152.4" pressure="0.94"/>
    <point x="269.82" y="151.23" pressure="0.79"/>
  </stroke>
  <stroke id="31" atlas="0" sx="844" sy="239" w="50" h="32" x="235" y="138" layer="0" colour="#8B6442" size="16.78">
    <point x="246.5" y="153.5" pressure="0.79"/>
    <point x="253.6" y="157.97" pressure="0.94"/>
    <point x="259.8" y="152.32" pressure="1.0"/>
    <point x="267.94" y="150.28" pressure="0.94"/>
    <point x="273.96" y="156.12" pressure="0.79"/>
  </stroke>
  <stroke id="32" atlas="0" sx="1097" sy="239" w="50" h="31" x="255" y="84" layer="0" colour="#9F7A5C" size="16.78">
    <point x="266.5" y="96.5" pressure="0.79"/>
    <point x="273.38" y="101.3" pressure="0.94"/>
    <point x="279.74" y="95.82" pressure="1.0"/>
    <point x="285.76" y="101.66" pressure="0.94"/>
    <point x="293.95" y="103.49" pressure="0.79"/>
  </stroke>
  <stroke id="33" atlas="0" sx="1924" sy="143" w="47" h="43" x="16" y="63" layer="0" colour="#754728" size="16.78">
    <point x="51.5" y="74.5" pressure="0.79"/>
    <point x="43.89" y="78.04" pressure="0.94"/>
    <point x="36.56" y="82.11" pressure="1.0"/>
    <point x="33.78" y="90.03" pressure="0.94"/>
    <point x="27.2" y="95.23" pressure="0.79"/>
  </stroke>
  <stroke id="34" atlas="0" sx="276" sy="143" w="40" h="50" x="74" y="167" layer="0" colour="#AE8976" size="16.78">
    <point x="85.5" y="178.5" pressure="0.79"/>
    <point x="90.89" y="184.93" pressure="0.94"/>
    <point x="93.86" y="192.78" pressure="1.0"/>
    <point x="96.59" y="200.71" pressure="0.94"/>
    <point x="103.22" y="205.86" pressure="0.79"/>
  </stroke>
  <stroke id="35" atlas="0" sx="1344" sy="0" w="34" h="55" x="124" y="17" layer="0" colour="#A17858" size="16.78">
    <point x="142.5" y="60.5" pressure="0.78"/>
    <point x="141.92" y="52.13" pressure="0.91"/>
    <point x="136.21" y="45.98" pressure="0.99"/>
    <point x="136.99" y="37.63" pressure="0.99"/>
    <point x="138.72" y="29.42" pressure="0.91"/>
    <point x="147.1" y="29.82" pressure="0.78"/>
  </stroke>
  <stroke id="36" atlas="0" sx="1272" sy="0" w="27" h="56" x="8" y="180" layer="0" colour="#B19286" size="16.78">
    <point x="21.5" y="191.5" pressure="0.79"/>
    <point x="21.65" y="199.89" pressure="0.94"/>
    <point x="22.55" y="208.23" pressure="1.0"/>
    <point x="20.22" y="216.29" pressure="0.94"/>
    <point x="18.91" y="224.58" pressure="0.79"/>
  </stroke>
  <stroke id="37" atlas="0" sx="1593" sy="239" w="56" h="28" x="18" y="46" layer="0" colour="#966C49" size="16.78">
    <point x="29.5" y="57.5" pressure="0.79"/>
    <point x="37.8" y="58.71" pressure="0.94"/>
    <point x="45.86" y="61.06" pressure="1.0"/>
    <point x="54.23" y="61.56" pressure="0.94"/>
    <point x="62.57" y="62.51" pressure="0.79"/>
  </stroke>
  <stroke id="38" atlas="0" sx="439" sy="195" w="37" h="41" x="54" y="199" layer="0" colour="#B08F7F" size="16.78">
    <point x="79.5" y="239.5" pressure="0.79"/>
    <point x="76.68" y="231.6" pressure="0.94"/>
    <point x="73.69" y="223.76" pressure="1.0"/>
    <point x="71.53" y="215.65" pressure="0.94"/>
    <point x="65.33" y="210.0" pressure="0.79"/>
  </stroke>
  <stroke id="39" atlas="0" sx="1193" sy="239" w="35" h="31" x="108" y="0" layer="0" colour="#856044" size="16.78">
    <point x="119.5" y="19.5" pressure="0.81"/>
    <point x="127.21" y="16.2" pressure="0.98"/>
    <point x="126.07" y="7.89" pressure="0.98"/>
    <point x="132.05" y="2.0" pressure="0.81"/>
  </stroke>
  <stroke id="40" atlas="0" sx="1383" sy="275" w="36" h="19" x="93" y="0" layer="0" colour="#7A5439" size="16.78">
    <point x="117.5" y="6.5" pressure="0.85"/>
    <point x="109.12" y="6.88" pressure="1.0"/>
    <point x="104.3" y="0.02" pressure="0.85"/>
  </stroke>
  <stroke id="41" atlas="0" sx="1939" sy="0" w="33" h="52" x="225" y="0" layer="0" colour="#9F786B" size="16.78">
    <point x="246.5" y="10.5" pressure="0.79"/>
    <point x="242.19" y="17.7" pressure="0.94"/>
    <point x="237.18" y="24.43" pressure="1.0"/>
    <point x="240.3" y="32.22" pressure="0.94"/>
    <point x="239.2" y="40.54" pressure="0.79"/>
  </stroke>
  <stroke id="42" atlas="0" sx="990" sy="0" w="40" h="60" x="261" y="0" layer="0" colour="#9B756B" size="16.78">
    <point x="272.5" y="48.5" pressure="0.77"/>
    <point x="279.54" y="43.94" pressure="0.89"/>
    <point x="282.02" y="35.93" pressure="0.97"/>
    <point x="278.3" y="28.41" pressure="1.0"/>
    <point x="280.12" y="20.22" pressure="0.97"/>
    <point x="285.08" y="13.45" pressure="0.89"/>
    <point x="289.76" y="6.49" pressure="0.77"/>
  </stroke>
  <stroke id="43" atlas="0" sx="1546" sy="143" w="41" h="45" x="99" y="72" layer="0" colour="#382C17" size="16.78">
    <point x="128.5" y="83.5" pressure="0.79"/>
    <point x="123.59" y="90.3" pressure="0.94"/>
    <point x="123.97" y="98.68" pressure="1.0"/>
    <point x="118.72" y="105.23" pressure="0.94"/>
    <point x="110.34" y="105.54" pressure="0.79"/>
  </stroke>
  <stroke id="44" atlas="0" sx="355" sy="195" w="41" h="41" x="0" y="59" layer="0" colour="#85654E" size="16.78">
    <point x="2.5" y="88.5" pressure="0.79"/>
    <point x="9.63" y="84.08" pressure="0.94"/>
    <point x="17.1" y="80.27" pressure="1.0"/>
    <point x="23.63" y="74.99" pressure="0.94"/>
    <point x="30.13" y="69.69" pressure="0.79"/>
  </stroke>
  <stroke id="45" atlas="0" sx="279" sy="0" w="101" h="85" x="14" y="51" layer="0" colour="#876042" size="16.78">
    <point x="24.5" y="77.5" pressure="0.73"/>
    <point x="30.94" y="72.12" pressure="0.78"/>
    <point x="36.35" y="65.71" pressure="0.83"/>
    <point x="44.06" y="62.39" pressure="0.88"/>
    <point x="52.45" y="62.54" pressure="0.92"/>
    <point x="60.73" y="63.87" pressure="0.96"/>
    <point x="68.96" y="65.5" pressure="0.98"/>
    <point x="75.51" y="70.74" pressure="0.99"/>
    <point x="74.54" y="79.08" pressure="1.0"/>
    <point x="66.85" y="82.44" pressure="0.99"/>
    <point x="67.48" y="90.8" pressure="0.98"/>
    <point x="71.82" y="97.99" pressure="0.96"/>
    <point x="78.7" y="102.79" pressure="0.92"/>
    <point x="85.9" y="107.08" pressure="0.88"/>
    <point x="92.43" y="112.35" pressure="0.83"/>
    <point x="98.58" y="118.06" pressure="0.78"/>
    <point x="103.74" y="124.68" pressure="0.73"/>
  </stroke>
  <stroke id="46" atlas="0" sx="0" sy="0" w="46" h="142" x="200" y="28" layer="0" colour="#935E2E" size="16.78">
    <point x="211.5" y="159.5" pressure="0.73"/>
    <point x="213.38" y="151.32" pressure="0.78"/>
    <point x="213.48" y="142.93" pressure="0.83"/>
    <point x="211.69" y="134.74" pressure="0.88"/>
    <point x="214.53" y="126.84" pressure="0.92"/>
    <point x="217.93" y="119.18" pressure="0.96"/>
    <point x="218.79" y="110.83" pressure="0.98"/>
    <point x="218.97" y="102.44" pressure="0.99"/>
    <point x="222.21" y="94.7" pressure="1.0"/>
    <point x="227.84" y="88.48" pressure="0.99"/>
    <point x="233.7" y="82.48" pressure="0.98"/>
    <point x="228.39" y="75.99" pressure="0.96"/>
    <point x="226.54" y="67.8" pressure="0.92"/>
    <point x="224.02" y="59.8" pressure="0.88"/>
    <point x="221.66" y="51.75" pressure="0.83"/>
    <point x="217.51" y="44.46" pressure="0.78"/>
    <point x="223.3" y="38.39" pressure="0.73"/>
  </stroke>
  <stroke id="47" atlas="0" sx="566" sy="143" w="106" h="49" x="21" y="127" layer="0" colour="#8F623E" size="16.78">
    <point x="92.5" y="137.5" pressure="0.73"/>
    <point x="100.74" y="139.09" pressure="0.78"/>
    <point x="108.76" y="141.55" pressure="0.83"/>
    <point x="115.08" y="147.07" pressure="0.88"/>
    <point x="114.26" y="155.42" pressure="0.92"/>
    <point x="105.87" y="155.33" pressure="0.96"/>
    <point x="97.64" y="156.94" pressure="0.98"/>
    <point x="89.26" y="156.45" pressure="0.99"/>
    <point x="81.3" y="153.8" pressure="1.0"/>
    <point x="72.92" y="153.49" pressure="0.99"/>
    <point x="64.57" y="152.62" pressure="0.98"/>
    <point x="56.36" y="150.89" pressure="0.96"/>
    <point x="48.24" y="148.79" pressure="0.92"/>
    <point x="40.13" y="146.65" pressure="0.88"/>
    <point x="32.17" y="149.3" pressure="0.83"/>
    <point x="34.66" y="157.31" pressure="0.78"/>
    <point x="37.78" y="165.1" pressure="0.73"/>
  </stroke>
  <stroke id="48" atlas="0" sx="1603" sy="275" w="39" h="18" x="235" y="222" layer="0" colour="#C1A797" size="16.78">
    <point x="262.5" y="233.5" pressure="0.85"/>
    <point x="254.92" y="237.1" pressure="1.0"/>
    <point x="246.54" y="236.95" pressure="0.85"/>
  </stroke>
  <stroke id="49" atlas="0" sx="1059" sy="143" w="34" h="47" x="43" y="193" layer="0" colour="#B49485" size="16.78">
    <point x="65.5" y="232.5" pressure="0.79"/>
    <point x="62.6" y="224.63" pressure="0.94"/>
    <point x="63.46" y="216.28" pressure="1.0"/>
    <point x="56.34" y="211.85" pressure="0.94"/>
    <point x="54.25" y="203.72" pressure="0.79"/>
  </stroke>
  <stroke id="50" atlas="0" sx="1600" sy="0" w="30" h="54" x="139" y="1" layer="0" colour="#865F3F" size="16.78">
    <point x="150.5" y="43.5" pressure="0.79"/>
    <point x="151.62" y="35.18" pressure="0.94"/>
    <point x="156.71" y="28.52" pressure="1.0"/>
    <point x="155.82" y="20.17" pressure="0.94"/>
    <point x="156.9" y="11.85" pressure="0.79"/>
  </stroke>
  <stroke id="51" atlas="0" sx="878" sy="143" w="52" h="47" x="232" y="193" layer="0" colour="#997D68" size="16.78">
    <point x="269.5" y="204.5" pressure="0.78"/>
    <point x="272.19" y="212.45" pressure="0.91"/>
    <point x="264.57" y="215.95" pressure="0.99"/>
    <point x="257.57" y="220.57" pressure="0.99"/>
    <point x="250.36" y="224.86" pressure="0.91"/>
    <point x="243.14" y="229.14" pressure="0.78"/>
  </stroke>
  <stroke id="52" atlas="0" sx="1113" sy="195" w="52" h="38" x="70" y="202" layer="0" colour="#A37E6C" size="16.78">
    <point x="110.5" y="233.5" pressure="0.78"/>
    <point x="108.4" y="225.38" pressure="0.91"/>
    <point x="101.81" y="220.19" pressure="0.99"/>
    <point x="95.86" y="214.27" pressure="0.99"/>
    <point x="88.36" y="218.02" pressure="0.91"/>
    <point x="80.82" y="214.35" pressure="0.78"/>
  </stroke>
  <stroke id="53" atlas="0" sx="1212" sy="195" w="42" h="38" x="275" y="185" layer="0" colour="#897368" size="16.78">
    <point x="286.5" y="202.5" pressure="0.79"/>
    <point x="294.24" y="199.26" pressure="0.94"/>
    <point x="302.18" y="196.55" pressure="1.0"/>
    <point x="305.66" y="204.19" pressure="0.94"/>
    <point x="301.94" y="211.7" pressure="0.79"/>
  </stroke>
  <stroke id="54" atlas="0" sx="1253" sy="143" w="41" h="46" x="38" y="187" layer="0" colour="#B49282" size="16.78">
    <point x="67.5" y="221.5" pressure="0.79"/>
    <point x="67.11" y="213.12" pressure="0.94"/>
    <point x="59.97" y="208.71" pressure="1.0"/>
    <point x="57.34" y="200.74" pressure="0.94"/>
    <point x="49.37" y="198.12" pressure="0.79"/>
  </stroke>
  <stroke id="55" atlas="0" sx="842" sy="143" w="35" h="48" x="23" y="0" layer="0" colour="#9E795A" size="16.78">
    <point x="38.5" y="36.5" pressure="0.79"/>
    <point x="35.14" y="28.81" pressure="0.94"/>
    <point x="39.83" y="21.85" pressure="1.0"/>
    <point x="43.77" y="14.44" pressure="0.94"/>
    <point x="47.17" y="6.77" pressure="0.79"/>
  </stroke>
  <stroke id="56" atlas="0" sx="1460" sy="143" w="42" h="45" x="53" y="49" layer="0" colour="#A87F5B" size="16.78">
    <point x="83.5" y="60.5" pressure="0.79"/>
    <point x="75.88" y="64.01" pressure="0.94"/>
    <point x="77.23" y="72.3" pressure="1.0"/>
    <point x="70.5" y="77.3" pressure="0.94"/>
    <point x="64.05" y="82.67" pressure="0.79"/>
  </stroke>
  <stroke id="57" atlas="0" sx="342" sy="275" w="53" h="24" x="162" y="216" layer="0" colour="#987761" size="16.78">
    <point x="203.5" y="232.5" pressure="0.79"/>
    <point x="196.48" y="227.91" pressure="0.94"/>
    <point x="188.42" y="230.25" pressure="1.0"/>
    <point x="181.1" y="234.36" pressure="0.94"/>
    <point x="173.12" y="236.95" pressure="0.79"/>
  </stroke>
  <stroke id="58" atlas="0" sx="160" sy="195" w="44" h="42" x="18" y="104" layer="0" colour="#B38C73" size="16.78">
    <point x="31.5" y="115.5" pressure="0.79"/>
    <point x="29.72" y="123.7" pressure="0.94"/>
    <point x="35.55" y="129.74" pressure="1.0"/>
    <point x="42.93" y="133.73" pressure="0.94"/>
    <point x="51.26" y="134.71" pressure="0.79"/>
  </stroke>
  <stroke id="59" atlas="0" sx="381" sy="0" w="44" h="83" x="147" y="141" layer="0" colour="#9A7460" size="16.78">
    <point x="159.5" y="212.5" pressure="0.74"/>
    <point x="167.89" y="212.39" pressure="0.82"/>
    <point x="176.27" y="211.91" pressure="0.9"/>
    <point x="179.52" y="204.17" pressure="0.95"/>
    <point x="177.65" y="195.99" pressure="0.99"/>
    <point x="173.12" y="188.93" pressure="1.0"/>
    <point x="167.16" y="183.03" pressure="0.99"/>
    <point x="163.01" y="175.74" pressure="0.95"/>
    <point x="163.52" y="167.36" pressure="0.9"/>
    <point x="161.75" y="159.16" pressure="0.82"/>
    <point x="157.91" y="151.71" pressure="0.74"/>
  </stroke>
  <stroke id="60" atlas="0" sx="426" sy="0" w="55" h="81" x="154" y="61" layer="0" colour="#9A7457" size="16.78">
    <point x="184.5" y="96.5" pressure="0.73"/>
    <point x="189.62" y="103.15" pressure="0.78"/>
    <point x="190.04" y="111.53" pressure="0.83"/>
    <point x="190.51" y="119.9" pressure="0.88"/>
    <point x="187.63" y="127.78" pressure="0.92"/>
    <point x="179.67" y="130.44" pressure="0.96"/>
    <point x="175.79" y="123.0" pressure="0.98"/>
    <point x="178.42" y="115.03" pressure="0.99"/>
    <point x="176.13" y="106.95" pressure="1.0"/>
    <point x="171.71" y="99.82" pressure="0.99"/>
    <point x="168.7" y="91.99" pressure="0.98"/>
    <point x="166.87" y="83.8" pressure="0.96"/>
    <point x="166.55" y="75.42" pressure="0.92"/>
    <point x="174.82" y="74.02" pressure="0.88"/>
    <point x="182.93" y="71.88" pressure="0.83"/>
    <point x="189.6" y="76.98" pressure="0.78"/>
    <point x="197.98" y="76.63" pressure="0.73"/>
  </stroke>
  <stroke id="61" atlas="0" sx="1972" sy="143" w="47" h="43" x="113" y="65" layer="0" colour="#332514" size="16.78">
    <point x="124.5" y="76.5" pressure="0.79"/>
    <point x="132.82" y="77.61" pressure="0.94"/>
    <point x="138.22" y="84.03" pressure="1.0"/>
    <point x="144.14" y="89.97" pressure="0.94"/>
    <point x="148.59" y="97.08" pressure="0.79"/>
  </stroke>
  <stroke id="62" atlas="0" sx="1764" sy="143" w="36" h="44" x="78" y="167" layer="0" colour="#BB9270" size="16.78">
    <point x="102.5" y="182.5" pressure="0.79"/>
    <point x="95.24" y="178.29" pressure="0.94"/>
    <point x="89.52" y="184.42" pressure="1.0"/>
    <point x="93.73" y="191.68" pressure="0.94"/>
    <point x="95.57" y="199.87" pressure="0.79"/>
  </stroke>
  <stroke id="63" atlas="0" sx="673" sy="143" w="40" h="49" x="56" y="155" layer="0" colour="#A57C65" size="16.78">
    <point x="70.5" y="166.5" pressure="0.79"/>
    <point x="67.41" y="174.3" pressure="0.94"/>
    <point x="73.55" y="180.02" pressure="1.0"/>
    <point x="77.98" y="187.14" pressure="0.94"/>
    <point x="84.47" y="192.46" pressure="0.79"/>
  </stroke>
  <stroke id="64" atlas="0" sx="47" sy="0" w="53" h="95" x="132" y="74" layer="0" colour="#613F25" size="16.78">
    <point x="142.5" y="84.5" pressure="0.74"/>
    <point x="148.35" y="90.52" pressure="0.82"/>
    <point x="150.98" y="98.48" pressure="0.9"/>
    <point x="152.37" y="106.76" pressure="0.95"/>
    <point x="153.66" y="115.05" pressure="0.99"/>
    <point x="154.86" y="123.35" pressure="1.0"/>
    <point x="156.65" y="131.55" pressure="0.99"/>
    <point x="160.69" y="138.9" pressure="0.95"/>
    <point x="161.66" y="147.23" pressure="0.9"/>
    <point x="168.44" y="152.17" pressure="0.82"/>
    <point x="174.07" y="158.39" pressure="0.74"/>
  </stroke>
  <stroke id="65" atlas="0" sx="169" sy="239" w="41" h="35" x="258" y="205" layer="0" colour="#BEA798" size="16.78">
    <point x="269.5" y="228.5" pressure="0.78"/>
    <point x="269.84" y="220.12" pressure="0.91"/>
    <point x="277.4" y="216.48" pressure="0.99"/>
    <point x="285.08" y="219.86" pressure="0.99"/>
    <point x="286.91" y="228.05" pressure="0.91"/>
    <point x="283.77" y="235.83" pressure="0.78"/>
  </stroke>
  <stroke id="66" atlas="0" sx="1210" sy="143" w="42" h="46" x="0" y="44" layer="0" colour="#8C674A" size="16.78">
    <point x="9.5" y="78.5" pressure="0.79"/>
    <point x="11.18" y="70.28" pressure="0.94"/>
    <point x="17.97" y="65.35" pressure="1.0"/>
    <point x="25.34" y="61.33" pressure="0.94"/>
    <point x="30.72" y="54.9" pressure="0.79"/>
  </stroke>
  <stroke id="67" atlas="0" sx="1375" sy="239" w="52" h="29" x="246" y="154" layer="0" colour="#BCA8A7" size="16.78">
    <point x="286.5" y="171.5" pressure="0.79"/>
    <point x="278.84" y="168.07" pressure="0.94"/>
    <point x="270.57" y="169.49" pressure="1.0"/>
    <point x="262.39" y="171.34" pressure="0.94"/>
    <point x="257.08" y="164.85" pressure="0.79"/>
  </stroke>
  <stroke id="68" atlas="0" sx="0" sy="239" w="60" h="35" x="237" y="130" layer="0" colour="#7A5E4E" size="16.78">
    <point x="285.5" y="149.5" pressure="0.78"/>
    <point x="277.83" y="152.9" pressure="0.91"/>
    <point x="269.76" y="150.59" pressure="0.99"/>
    <point x="264.66" y="143.93" pressure="0.99"/>
    <point x="256.43" y="142.27" pressure="0.91"/>
    <point x="248.14" y="140.97" pressure="0.78"/>
  </stroke>
  <stroke id="69" atlas="0" sx="1255" sy="195" w="34" h="38" x="286" y="28" layer="0" colour="#816A5F" size="16.78">
    <point x="316.5" y="53.5" pressure="0.79"/>
    <point x="308.17" y="52.48" pressure="0.94"/>
    <point x="299.91" y="53.91" pressure="1.0"/>
    <point x="297.86" y="45.78" pressure="0.94"/>
    <point x="303.07" y="39.21" pressure="0.79"/>
  </stroke>
  <stroke id="70" atlas="0" sx="1290" sy="195" w="33" h="38" x="197" y="0" layer="0" colour="#7A5639" size="16.78">
    <point x="218.5" y="26.5" pressure="0.81"/>
    <point x="215.89" y="18.53" pressure="0.98"/>
    <point x="214.02" y="10.35" pressure="0.98"/>
    <point x="208.52" y="4.01" pressure="0.81"/>
  </stroke>
  <stroke id="71" atlas="0" sx="1723" sy="195" w="50" h="36" x="262" y="117" layer="0" colour="#7C604D" size="16.78">
    <point x="273.5" y="141.5" pressure="0.79"/>
    <point x="276.46" y="133.65" pressure="0.94"/>
    <point x="284.85" y="133.89" pressure="1.0"/>
    <point x="292.44" y="130.31" pressure="0.94"/>
    <point x="300.55" y="128.18" pressure="0.79"/>
  </stroke>
  <stroke id="72" atlas="0" sx="1094" sy="143" w="33" h="47" x="218" y="0" layer="0" colour="#966F4D" size="16.78">
    <point x="229.5" y="6.5" pressure="0.79"/>
    <point x="236.24" y="11.5" pressure="0.94"/>
    <point x="236.0" y="19.89" pressure="1.0"/>
    <point x="238.04" y="28.02" pressure="0.94"/>
    <point x="240.26" y="36.11" pressure="0.79"/>
  </stroke>
  <stroke id="73" atlas="0" sx="800" sy="143" w="41" h="48" x="118" y="95" layer="0" colour="#733D1A" size="16.78">
    <point x="147.5" y="131.5" pressure="0.79"/>
    <point x="142.54" y="124.73" pressure="0.94"/>
    <point x="137.72" y="117.87" pressure="1.0"/>
    <point x="129.96" y="114.67" pressure="0.94"/>
    <point x="132.02" y="106.53" pressure="0.79"/>
  </stroke>
  <stroke id="74" atlas="0" sx="1981" sy="239" w="42" h="26" x="278" y="111" layer="0" colour="#A38C81" size="16.78">
    <point x="289.5" y="122.5" pressure="0.81"/>
    <point x="297.89" y="122.5" pressure="0.98"/>
    <point x="306.21" y="123.55" pressure="0.98"/>
    <point x="314.36" y="125.56" pressure="0.81"/>
  </stroke>
  <stroke id="75" atlas="0" sx="1503" sy="143" w="42" h="45" x="113" y="126" layer="0" colour="#9B6C40" size="16.78">
    <point x="124.5" y="137.5" pressure="0.79"/>
    <point x="132.39" y="140.35" pressure="0.94"/>
    <point x="139.91" y="144.08" pressure="1.0"/>
    <point x="143.11" y="151.83" pressure="0.94"/>
    <point x="143.31" y="160.22" pressure="0.79"/>
  </stroke>
  <stroke id="76" atlas="0" sx="1037" sy="195" w="75" h="38" x="245" y="93" layer="0" colour="#B29895" size="16.78">
    <point x="316.5" y="112.5" pressure="0.75"/>
    <point x="308.19" y="111.38" pressure="0.85"/>
    <point x="300.0" y="109.55" pressure="0.93"/>
    <point x="291.85" y="107.53" pressure="0.98"/>
    <point x="283.72" y="105.47" pressure="1.0"/>
    <point x="275.34" y="105.85" pressure="0.98"/>
    <point x="268.01" y="109.93" pressure="0.93"/>
    <point x="260.09" y="112.72" pressure="0.85"/>
    <point x="256.05" y="120.07" pressure="0.75"/>
  </stroke>
  <stroke id="77" atlas="0" sx="1867" sy="195" w="43" h="36" x="277" y="140" layer="0" colour="#937B70" size="16.78">
    <point x="315.5" y="151.5" pressure="0.79"/>
    <point x="308.78" y="156.53" pressure="0.94"/>
    <point x="303.58" y="163.11" pressure="1.0"/>
    <point x="295.25" y="164.09" pressure="0.94"/>
    <point x="288.25" y="159.47" pressure="0.79"/>
  </stroke>
  <stroke id="78" atlas="0" sx="174" sy="143" w="51" h="50" x="0" y="84" layer="0" colour="#A4795B" size="16.78">
    <point x="39.5" y="95.5" pressure="0.77"/>
    <point x="32.48" y="100.09" pressure="0.89"/>
    <point x="24.86" y="103.62" pressure="0.97"/>
    <point x="17.72" y="108.02" pressure="1.0"/>
    <point x="15.23" y="116.03" pressure="0.97"/>
    <point x="6.91" y="114.88" pressure="0.89"/>
    <point x="4.37" y="122.87" pressure="0.77"/>
  </stroke>
  <stroke id="79" atlas="0" sx="1383" sy="195" w="52" h="37" x="80" y="95" layer="0" colour="#885F3B" size="16.78">
    <point x="120.5" y="120.5" pressure="0.79"/>
    <point x="112.28" y="118.81" pressure="0.94"/>
    <point x="104.75" y="115.12" pressure="1.0"/>
    <point x="97.81" y="110.41" pressure="0.94"/>
    <point x="90.88" y="105.67" pressure="0.79"/>
  </stroke>
  <stroke id="80" atlas="0" sx="931" sy="143" w="46" h="47" x="12" y="137" layer="0" colour="#906248" size="16.78">
    <point x="46.5" y="172.5" pressure="0.79"/>
    <point x="40.35" y="166.8" pressure="0.94"/>
    <point x="33.54" y="161.89" pressure="1.0"/>
    <point x="27.7" y="155.86" pressure="0.94"/>
    <point x="23.6" y="148.54" pressure="0.79"/>
  </stroke>
  <stroke id="81" atlas="0" sx="1300" sy="0" w="43" h="55" x="210" y="87" layer="0" colour="#594529" size="16.78">
    <point x="241.5" y="98.5" pressure="0.78"/>
    <point x="239.62" y="106.68" pressure="0.91"/>
    <point x="238.4" y="114.98" pressure="0.99"/>
    <point x="234.59" y="122.45" pressure="0.99"/>
    <point x="229.81" y="129.35" pressure="0.91"/>
    <point x="221.45" y="130.14" pressure="0.78"/>
  </stroke>
  <stroke id="82" atlas="0" sx="248" sy="195" w="38" h="42" x="166" y="10" layer="0" colour="#856146" size="16.78">
    <point x="177.5" y="34.5" pressure="0.79"/>
    <point x="183.58" y="40.28" pressure="0.94"/>
    <point x="191.41" y="37.25" pressure="1.0"/>
    <point x="190.48" y="28.92" pressure="0.94"/>
    <point x="187.11" y="21.23" pressure="0.79"/>
  </stroke>
  <stroke id="83" atlas="0" sx="0" sy="195" w="45" h="43" x="104" y="197" layer="0" colour="#967160" size="16.78">
    <point x="137.5" y="232.5" pressure="0.79"/>
    <point x="131.27" y="226.88" pressure="0.94"/>
    <point x="125.0" y="221.31" pressure="1.0"/>
    <point x="119.72" y="214.79" pressure="0.94"/>
    <point x="114.97" y="207.87" pressure="0.79"/>
  </stroke>
  <stroke id="84" atlas="0" sx="356" sy="143" w="36" h="50" x="194" y="80" layer="0" colour="#A67B57" size="16.78">
    <point x="205.5" y="118.5" pressure="0.79"/>
    <point x="213.2" y="115.18" pressure="0.94"/>
    <point x="213.24" y="106.79" pressure="1.0"/>
    <point x="215.14" y="98.61" pressure="0.94"/>
    <point x="218.67" y="91.01" pressure="0.79"/>
  </stroke>
  <stroke id="85" atlas="0" sx="1413" sy="0" w="27" h="55" x="200" y="125" layer="0" colour="#875023" size="16.78">
    <point x="214.5" y="168.5" pressure="0.79"/>
    <point x="212.09" y="160.46" pressure="0.94"/>
    <point x="213.96" y="152.29" pressure="1.0"/>
    <point x="214.66" y="143.92" pressure="0.94"/>
    <point x="212.16" y="135.91" pressure="0.79"/>
  </stroke>
  <stroke id="86" atlas="0" sx="393" sy="143" w="36" h="50" x="98" y="190" layer="0" colour="#9E7966" size="16.78">
    <point x="122.5" y="231.5" pressure="0.79"/>
    <point x="119.29" y="223.75" pressure="0.94"/>
    <point x="114.78" y="216.67" pressure="1.0"/>
    <point x="110.25" y="209.61" pressure="0.94"/>
    <point x="110.92" y="201.25" pressure="0.79"/>
  </stroke>
  <stroke id="87" atlas="0" sx="1166" sy="195" w="45" h="38" x="186" y="9" layer="0" colour="#715036" size="16.78">
    <point x="213.5" y="35.5" pressure="0.79"/>
    <point x="218.97" y="29.14" pressure="0.94"/>
    <point x="213.09" y="23.16" pressure="1.0"/>
    <point x="205.0" y="20.93" pressure="0.94"/>
    <point x="197.03" y="23.55" pressure="0.79"/>
  </stroke>
  <stroke id="88" atlas="0" sx="1319" sy="239" w="55" h="29" x="255" y="144" layer="0" colour="#8D7976" size="16.78">
    <point x="298.5" y="161.5" pressure="0.79"/>
    <point x="291.01" y="157.71" pressure="0.94"/>
    <point x="282.77" y="156.12" pressure="1.0"/>
    <point x="274.57" y="157.87" pressure="0.94"/>
    <point x="266.31" y="156.38" pressure="0.79"/>
  </stroke>
  <stroke id="89" atlas="0" sx="342" sy="239" w="51" h="34" x="256" y="52" layer="0" colour="#907D77" size="16.78">
    <point x="295.5" y="74.5" pressure="0.79"/>
    <point x="292.36" y="66.72" pressure="0.94"/>
    <point x="284.08" y="65.35" pressure="1.0"/>
    <point x="275.75" y="64.42" pressure="0.94"/>
    <point x="267.51" y="62.8" pressure="0.79"/>
  </stroke>
  <stroke id="90" atlas="0" sx="1488" sy="195" w="49" h="37" x="176" y="45" layer="0" colour="#906848" size="16.78">
    <point x="213.5" y="56.5" pressure="0.79"/>
    <point x="210.85" y="64.46" pressure="0.94"/>
    <point x="202.52" y="63.43" pressure="1.0"/>
    <point x="194.84" y="66.81" pressure="0.94"/>
    <point x="187.57" y="70.99" pressure="0.79"/>
  </stroke>
  <stroke id="91" atlas="0" sx="574" sy="195" w="45" h="40" x="218" y="151" layer="0" colour="#957969" size="16.78">
    <point x="251.5" y="162.5" pressure="0.79"/>
    <point x="247.44" y="169.84" pressure="0.94"/>
    <point x="242.24" y="176.43" pressure="1.0"/>
    <point x="234.46" y="173.31" pressure="0.94"/>
    <point x="229.23" y="179.87" pressure="0.79"/>
  </stroke>
  <stroke id="92" atlas="0" sx="535" sy="143" w="30" h="50" x="2" y="95" layer="0" colour="#845638" size="16.78">
    <point x="20.5" y="133.5" pressure="0.79"/>
    <point x="16.26" y="126.26" pressure="0.94"/>
    <point x="13.84" y="118.22" pressure="1.0"/>
    <point x="19.95" y="112.47" pressure="0.94"/>
    <point x="14.42" y="106.16" pressure="0.79"/>
  </stroke>
  <stroke id="93" atlas="0" sx="2005" sy="0" w="39" h="51" x="183" y="186" layer="0" colour="#987056" size="16.78">
    <point x="210.5" y="197.5" pressure="0.79"/>
    <point x="204.26" y="203.11" pressure="0.94"/>
    <point x="199.16" y="209.77" pressure="1.0"/>
    <point x="195.51" y="217.33" pressure="0.94"/>
    <point x="193.96" y="225.57" pressure="0.79"/>
  </stroke>
  <stroke id="94" atlas="0" sx="557" sy="0" w="71" h="77" x="242" y="0" layer="0" colour="#7E635D" size="16.78">
    <point x="296.5" y="49.5" pressure="0.73"/>
    <point x="301.17" y="56.47" pressure="0.79"/>
    <point x="300.86" y="64.85" pressure="0.85"/>
    <point x="292.48" y="65.33" pressure="0.9"/>
    <point x="284.12" y="64.68" pressure="0.94"/>
    <point x="275.78" y="63.8" pressure="0.97"/>
    <point x="267.64" y="61.73" pressure="0.99"/>
    <point x="264.87" y="53.81" pressure="1.0"/>
    <point x="262.87" y="45.66" pressure="0.99"/>
    <point x="255.3" y="42.06" pressure="0.97"/>
    <point x="254.06" y="33.77" pressure="0.94"/>
    <point x="257.93" y="26.32" pressure="0.9"/>
    <point x="259.4" y="18.06" pressure="0.85"/>
    <point x="264.77" y="11.62" pressure="0.79"/>
    <point x="269.16" y="4.47" pressure="0.73"/>
  </stroke>
  <stroke id="95" atlas="0" sx="103" sy="302" w="23" h="16" x="54" y="0" layer="0" colour="#AA8573" size="16.78">
    <point x="65.5" y="4.5" pressure="1.0"/>
  </stroke>
  <stroke id="96" atlas="0" sx="847" sy="275" w="17" h="23" x="0" y="89" layer="0" colour="#876247" size="16.78">
    <point x="5.5" y="100.5" pressure="1.0"/>
  </stroke>
  <stroke id="97" atlas="0" sx="1952" sy="195" w="39" h="36" x="281" y="116" layer="0" colour="#755948" size="16.78">
    <point x="298.5" y="140.5" pressure="0.79"/>
    <point x="292.59" y="134.55" pressure="0.94"/>
    <point x="297.55" y="127.78" pressure="1.0"/>
    <point x="305.89" y="128.67" pressure="0.94"/>
    <point x="314.0" y="130.84" pressure="0.79"/>
  </stroke>
  <stroke id="98" atlas="0" sx="202" sy="0" w="76" h="86" x="15" y="129" layer="0" colour="#8A5734" size="16.78">
    <point x="31.5" y="139.5" pressure="0.74"/>
    <point x="26.64" y="146.34" pressure="0.81"/>
    <point x="32.0" y="152.78" pressure="0.88"/>
    <point x="38.47" y="158.13" pressure="0.94"/>
    <point x="46.44" y="160.73" pressure="0.98"/>
    <point x="53.16" y="165.76" pressure="1.0"/>
    <point x="57.85" y="172.71" pressure="1.0"/>
    <point x="63.25" y="179.14" pressure="0.98"/>
    <point x="69.25" y="185.0" pressure="0.94"/>
    <point x="74.72" y="191.36" pressure="0.88"/>
    <point x="79.94" y="197.93" pressure="0.81"/>
    <point x="74.0" y="203.87" pressure="0.74"/>
  </stroke>
  <stroke id="99" atlas="0" sx="749" sy="239" w="19" h="33" x="0" y="0" layer="0" colour="#937A6D" size="16.78">
    <point x="5.5" y="21.5" pressure="0.85"/>
    <point x="5.97" y="13.12" pressure="1.0"/>
    <point x="7.28" y="4.84" pressure="0.85"/>
  </stroke>
  <stroke id="100" atlas="0" sx="1532" sy="0" w="34" h="54" x="175" y="129" layer="0" colour="#B88149" size="16.78">
    <point x="186.5" y="140.5" pressure="0.79"/>
    <point x="189.53" y="148.33" pressure="0.94"/>
    <point x="192.61" y="156.13" pressure="1.0"/>
    <point x="195.08" y="164.15" pressure="0.94"/>
    <point x="197.54" y="172.17" pressure="0.79"/>
  </stroke>
  <stroke id="101" atlas="0" sx="61" sy="239" w="53" h="35" x="226" y="130" layer="0" colour="#8E643F" size="16.78">
    <point x="237.5" y="153.5" pressure="0.79"/>
    <point x="245.52" y="151.02" pressure="0.94"/>
    <point x="253.39" y="148.11" pressure="1.0"/>
    <point x="259.97" y="142.91" pressure="0.94"/>
    <point x="268.23" y="141.46" pressure="0.79"/>
  </stroke>
  <stroke id="102" atlas="0" sx="223" sy="239" w="61" h="34" x="27" y="111" layer="0" colour="#A17557" size="16.78">
    <point x="38.5" y="130.5" pressure="0.78"/>
    <point x="46.43" y="133.23" pressure="0.91"/>
    <point x="54.78" y="132.44" pressure="0.99"/>
    <point x="62.75" y="129.8" pressure="0.99"/>
    <point x="68.73" y="123.92" pressure="0.91"/>
    <point x="76.97" y="122.35" pressure="0.78"/>
  </stroke>
  <stroke id="103" atlas="0" sx="1486" sy="0" w="45" h="54" x="195" y="66" layer="0" colour="#AC8361" size="16.78">
    <point x="206.5" y="108.5" pressure="0.78"/>
    <point x="211.8" y="101.99" pressure="0.91"/>
    <point x="213.48" y="93.77" pressure="0.99"/>
    <point x="214.54" y="85.45" pressure="0.99"/>
    <point x="220.75" y="79.81" pressure="0.91"/>
    <point x="228.69" y="77.09" pressure="0.78"/>
  </stroke>
  <stroke id="104" atlas="0" sx="1324" sy="195" w="58" h="37" x="226" y="61" layer="0" colour="#9E897E" size="16.78">
    <point x="272.5" y="72.5" pressure="0.78"/>
    <point x="264.42" y="74.77" pressure="0.91"/>
    <point x="260.47" y="82.17" pressure="0.99"/>
    <point x="253.01" y="86.01" pressure="0.99"/>
    <point x="245.43" y="82.41" pressure="0.91"/>
    <point x="237.04" y="82.78" pressure="0.78"/>
  </stroke>
  <stroke id="105" atlas="0" sx="1817" sy="275" w="31" h="17" x="289" y="0" layer="0" colour="#40291C" size="16.78">
    <point x="316.5" y="5.5" pressure="0.85"/>
    <point x="308.11" y="5.34" pressure="1.0"/>
    <point x="300.27" y="2.35" pressure="0.85"/>
  </stroke>
  <stroke id="106" atlas="0" sx="1927" sy="239" w="20" h="27" x="0" y="135" layer="0" colour="#976F4F" size="16.78">
    <point x="8.5" y="146.5" pressure="0.91"/>
    <point x="0.97" y="150.2" pressure="0.91"/>
  </stroke>
  <stroke id="107" atlas="0" sx="1630" sy="195" w="39" h="37" x="212" y="79" layer="0" colour="#29221A" size="16.78">
    <point x="230.5" y="104.5" pressure="0.79"/>
    <point x="238.02" y="100.77" pressure="0.94"/>
    <point x="238.39" y="92.39" pressure="1.0"/>
    <point x="230.15" y="90.78" pressure="0.94"/>
    <point x="223.12" y="95.35" pressure="0.79"/>
  </stroke>
  <stroke id="108" atlas="0" sx="115" sy="239" w="53" h="35" x="81" y="44" layer="0" colour="#966F52" size="16.78">
    <point x="92.5" y="67.5" pressure="0.79"/>
    <point x="100.42" y="64.74" pressure="0.94"/>
    <point x="108.51" y="62.5" pressure="1.0"/>
    <point x="116.58" y="60.22" pressure="0.94"/>
    <point x="123.12" y="54.96" pressure="0.79"/>
  </stroke>
  <stroke id="109" atlas="0" sx="90" sy="195" w="23" h="43" x="0" y="119" layer="0" colour="#906847" size="16.78">
    <point x="3.5" y="130.5" pressure="0.81"/>
    <point x="10.36" y="135.34" pressure="0.98"/>
    <point x="10.4" y="143.73" pressure="0.98"/>
    <point x="5.33" y="150.4" pressure="0.81"/>
  </stroke>
  <stroke id="110" atlas="0" sx="101" sy="0" w="100" h="89" x="0" y="151" layer="0" colour="#AB8A79" size="16.78">
    <point x="89.5" y="238.5" pressure="0.73"/>
    <point x="88.46" y="230.18" pressure="0.79"/>
    <point x="82.72" y="224.05" pressure="0.85"/>
    <point x="76.41" y="218.53" pressure="0.9"/>
    <point x="74.66" y="210.32" pressure="0.94"/>
    <point x="67.4" y="206.12" pressure="0.97"/>
    <point x="63.26" y="198.82" pressure="0.99"/>
    <point x="55.74" y="195.09" pressure="1.0"/>
    <point x="48.75" y="190.46" pressure="0.99"/>
    <point x="40.82" y="187.71" pressure="0.97"/>
    <point x="33.25" y="184.09" pressure="0.94"/>
    <point x="26.92" y="178.59" pressure="0.9"/>
    <point x="21.99" y="171.8" pressure="0.85"/>
    <point x="15.88" y="166.04" pressure="0.79"/>
    <point x="8.6" y="161.87" pressure="0.73"/>
  </stroke>
  <stroke id="111" atlas="0" sx="226" sy="143" w="49" h="50" x="94" y="29" layer="0" colour="#896140" size="16.78">
    <point x="129.5" y="40.5" pressure="0.77"/>
    <point x="131.54" y="48.64" pressure="0.89"/>
    <point x="130.26" y="56.93" pressure="0.97"/>
    <point x="125.51" y="63.84" pressure="1.0"/>
    <point x="117.99" y="60.12" pressure="0.97"/>
    <point x="113.08" y="66.93" pressure="0.89"/>
    <point x="104.71" y="67.5" pressure="0.77"/>
  </stroke>
  <stroke id="112" atlas="0" sx="1567" sy="0" w="32" h="54" x="127" y="165" layer="0" colour="#AA713B" size="16.78">
    <point x="147.5" y="176.5" pressure="0.79"/>
    <point x="143.61" y="183.93" pressure="0.94"/>
    <point x="144.01" y="192.31" pressure="1.0"/>
    <point x="142.08" y="200.48" pressure="0.94"/>
    <point x="138.19" y="207.91" pressure="0.79"/>
  </stroke>
  <stroke id="113" atlas="0" sx="1643" sy="275" w="30" h="18" x="2" y="0" layer="0" colour="#93735C" size="16.78">
    <point x="13.5" y="6.5" pressure="0.91"/>
    <point x="20.86" y="2.47" pressure="0.91"/>
  </stroke>
  <stroke id="114" atlas="0" sx="1973" sy="0" w="31" h="52" x="124" y="66" layer="0" colour="#5E4526" size="16.78">
    <point x="135.5" y="106.5" pressure="0.79"/>
    <point x="141.07" y="100.23" pressure="0.94"/>
    <point x="141.86" y="91.87" pressure="1.0"/>
    <point x="142.62" y="83.52" pressure="0.94"/>
    <point x="136.76" y="77.52" pressure="0.79"/>
  </stroke>
  <stroke id="115" atlas="0" sx="1774" sy="195" w="47" h="36" x="82" y="23" layer="0" colour="#835836" size="16.78">
    <point x="117.5" y="47.5" pressure="0.79"/>
    <point x="111.58" y="41.55" pressure="0.94"/>
    <point x="105.89" y="35.39" pressure="1.0"/>
    <point x="97.85" y="37.78" pressure="0.94"/>
    <point x="92.93" y="44.57" pressure="0.79"/>
  </stroke>
  <stroke id="116" atlas="0" sx="1849" sy="275" w="31" h="17" x="232" y="223" layer="0" colour="#C0A593" size="16.78">
    <point x="251.5" y="234.5" pressure="0.91"/>
    <point x="243.85" y="237.94" pressure="0.91"/>
  </stroke>
  <stroke id="117" atlas="0" sx="1631" sy="0" w="27" h="54" x="0" y="159" layer="0" colour="#A08175" size="16.78">
    <point x="5.5" y="170.5" pressure="0.79"/>
    <point x="9.67" y="177.78" pressure="0.94"/>
    <point x="11.28" y="186.01" pressure="1.0"/>
    <point x="13.57" y="194.08" pressure="0.94"/>
    <point x="16.23" y="202.04" pressure="0.79"/>
  </stroke>
  <stroke id="118" atlas="0" sx="1801" sy="143" w="35" h="44" x="0" y="23" layer="0" colour="#825938" size="16.78">
    <point x="18.5" y="34.5" pressure="0.79"/>
    <point x="17.27" y="42.8" pressure="0.94"/>
    <point x="10.76" y="48.09" pressure="1.0"/>
    <point x="15.39" y="55.09" pressure="0.94"/>
    <point x="23.71" y="54.02" pressure="0.79"/>
  </stroke>
  <stroke id="119" atlas="0" sx="1205" sy="0" w="66" h="56" x="208" y="184" layer="0" colour="#967A65" size="16.78">
    <point x="263.5" y="194.5" pressure="0.75"/>
    <point x="255.66" y="197.48" pressure="0.85"/>
    <point x="249.46" y="203.14" pressure="0.93"/>
    <point x="242.65" y="208.03" pressure="0.98"/>
    <point x="240.09" y="216.02" pressure="1.0"/>
    <point x="232.35" y="219.27" pressure="0.98"/>
    <point x="224.57" y="222.39" pressure="0.93"/>
    <point x="219.3" y="228.92" pressure="0.85"/>
    <point x="219.52" y="237.31" pressure="0.75"/>
  </stroke>
  <stroke id="120" atlas="0" sx="46" sy="195" w="43" h="43" x="262" y="181" layer="0" colour="#826C60" size="16.78">
    <point x="293.5" y="211.5" pressure="0.79"/>
    <point x="285.11" y="211.58" pressure="0.94"/>
    <point x="280.64" y="204.49" pressure="1.0"/>
    <point x="273.46" y="200.14" pressure="0.94"/>
    <point x="276.52" y="192.32" pressure="0.79"/>
  </stroke>
  <stroke id="121" atlas="0" sx="445" sy="239" w="47" h="34" x="143" y="187" layer="0" colour="#B88C6D" size="16.78">
    <point x="154.5" y="198.5" pressure="0.79"/>
    <point x="156.01" y="206.75" pressure="0.94"/>
    <point x="164.26" y="208.28" pressure="1.0"/>
    <point x="172.65" y="208.43" pressure="0.94"/>
    <point x="178.47" y="202.38" pressure="0.79"/>
  </stroke>
  <stroke id="122" atlas="0" sx="996" sy="195" w="40" h="39" x="280" y="5" layer="0" colour="#634435" size="16.78">
    <point x="319.5" y="19.5" pressure="0.76"/>
    <point x="311.11" y="19.36" pressure="0.87"/>
    <point x="302.75" y="18.63" pressure="0.95"/>
    <point x="294.52" y="16.99" pressure="0.99"/>
    <point x="292.21" y="25.06" pressure="0.99"/>
    <point x="298.78" y="30.28" pressure="0.95"/>
    <point x="307.04" y="31.71" pressure="0.87"/>
    <point x="315.36" y="32.81" pressure="0.76"/>
  </stroke>
  <stroke id="123" atlas="0" sx="789" sy="239" w="54" h="32" x="245" y="112" layer="0" colour="#986F4C" size="16.78">
    <point x="256.5" y="132.5" pressure="0.79"/>
    <point x="263.55" y="127.96" pressure="0.94"/>
    <point x="270.89" y="123.88" pressure="1.0"/>
    <point x="279.27" y="124.2" pressure="0.94"/>
    <point x="287.52" y="125.73" pressure="0.79"/>
  </stroke>
  <stroke id="124" atlas="0" sx="1870" sy="0" w="34" h="52" x="183" y="110" layer="0" colour="#C69566" size="16.78">
    <point x="200.5" y="150.5" pressure="0.79"/>
    <point x="205.03" y="143.44" pressure="0.94"/>
    <point x="203.33" y="135.22" pressure="1.0"/>
    <point x="199.92" y="127.55" pressure="0.94"/>
    <point x="194.28" y="121.34" pressure="0.79"/>
  </stroke>
  <stroke id="125" atlas="0" sx="1837" sy="239" w="55" h="27" x="33" y="132" layer="0" colour="#8C5A38" size="16.78">
    <point x="76.5" y="143.5" pressure="0.79"/>
    <point x="68.82" y="146.87" pressure="0.94"/>
    <point x="60.45" y="147.46" pressure="1.0"/>
    <point x="52.1" y="146.64" pressure="0.94"/>
    <point x="44.0" y="144.45" pressure="0.79"/>
  </stroke>
  <stroke id="126" atlas="0" sx="1375" sy="143" w="36" h="46" x="12" y="0" layer="0" colour="#8B5543" size="16.78">
    <point x="35.5" y="6.5" pressure="0.79"/>
    <point x="36.71" y="14.8" pressure="0.94"/>
    <point x="33.81" y="22.68" pressure="1.0"/>
    <point x="29.53" y="29.89" pressure="0.94"/>
    <point x="22.61" y="34.63" pressure="0.79"/>
  </stroke>
  <stroke id="127" atlas="0" sx="942" sy="239" w="40" h="32" x="280" y="82" layer="0" colour="#664D48" size="16.78">
    <point x="315.5" y="93.5" pressure="0.79"/>
    <point x="313.8" y="101.72" pressure="0.94"/>
    <point x="305.41" y="101.49" pressure="1.0"/>
    <point x="297.3" y="99.34" pressure="0.94"/>
    <point x="291.34" y="93.43" pressure="0.79"/>
  </stroke>
  <stroke id="128" atlas="0" sx="906" sy="195" w="44" h="39" x="68" y="201" layer="0" colour="#A68170" size="16.78">
    <point x="100.5" y="233.5" pressure="0.79"/>
    <point x="98.15" y="225.45" pressure="0.94"/>
    <point x="93.78" y="218.28" pressure="1.0"/>
    <point x="85.46" y="217.25" pressure="0.94"/>
    <point x="79.11" y="211.76" pressure="0.79"/>
  </stroke>
  <stroke id="129" atlas="0" sx="1871" sy="143" w="52" h="43" x="64" y="0" layer="0" colour="#896041" size="16.78">
    <point x="75.5" y="31.5" pressure="0.78"/>
    <point x="79.33" y="24.04" pressure="0.91"/>
    <point x="85.97" y="18.91" pressure="0.99"/>
    <point x="92.59" y="13.76" pressure="0.99"/>
    <point x="99.88" y="9.59" pressure="0.91"/>
    <point x="105.4" y="3.28" pressure="0.78"/>
  </stroke>
  <stroke id="130" atlas="0" sx="713" sy="0" w="33" h="69" x="219" y="6" layer="0" colour="#967152" size="16.78">
    <point x="235.5" y="17.5" pressure="0.77"/>
    <point x="236.64" y="25.81" pressure="0.89"/>
    <point x="239.68" y="33.63" pressure="0.97"/>
    <point x="237.21" y="41.65" pressure="1.0"/>
    <point x="231.09" y="47.39" pressure="0.97"/>
    <point x="232.06" y="55.72" pressure="0.89"/>
    <point x="234.52" y="63.74" pressure="0.77"/>
  </stroke>
  <stroke id="131" atlas="0" sx="1477" sy="239" w="41" h="29" x="10" y="0" layer="0" colour="#7D4F34" size="16.78">
    <point x="21.5" y="17.5" pressure="0.81"/>
    <point x="28.85" y="13.46" pressure="0.98"/>
    <point x="37.24" y="13.08" pressure="0.98"/>
    <point x="39.89" y="5.12" pressure="0.81"/>
  </stroke>
  <stroke id="132" atlas="0" sx="1588" sy="143" w="40" h="45" x="197" y="182" layer="0" colour="#8E6952" size="16.78">
    <point x="208.5" y="215.5" pressure="0.79"/>
    <point x="216.52" y="213.04" pressure="0.94"/>
    <point x="223.5" y="208.38" pressure="1.0"/>
    <point x="224.96" y="200.12" pressure="0.94"/>
    <point x="220.95" y="192.75" pressure="0.79"/>
  </stroke>
  <stroke id="133" atlas="0" sx="484" sy="302" w="23" h="14" x="216" y="226" layer="0" colour="#997C67" size="16.78">
    <point x="227.5" y="237.5" pressure="1.0"/>
  </stroke>
  <stroke id="134" atlas="0" sx="1650" sy="239" w="46" h="28" x="20" y="212" layer="0" colour="#BC9C8F" size="16.78">
    <point x="31.5" y="223.5" pressure="0.78"/>
    <point x="35.44" y="230.91" pressure="0.91"/>
    <point x="40.35" y="237.71" pressure="0.99"/>
    <point x="48.67" y="238.83" pressure="0.99"/>
    <point x="53.95" y="232.31" pressure="0.91"/>
    <point x="54.67" y="223.95" pressure="0.78"/>
  </stroke>
  <stroke id="135" atlas="0" sx="1587" sy="195" w="42" h="37" x="278" y="120" layer="0" colour="#705646" size="16.78">
    <point x="311.5" y="140.5" pressure="0.79"/>
    <point x="304.71" y="145.42" pressure="0.94"/>
    <point x="296.56" y="143.41" pressure="1.0"/>
    <point x="289.56" y="138.78" pressure="0.94"/>
    <point x="292.57" y="130.95" pressure="0.79"/>
  </stroke>
  <stroke id="136" atlas="0" sx="1436" sy="195" w="51" h="37" x="57" y="10" layer="0" colour="#875F42" size="16.78">
    <point x="96.5" y="21.5" pressure="0.79"/>
    <point x="88.11" y="21.61" pressure="0.94"/>
    <point x="80.34" y="24.77" pressure="1.0"/>
    <point x="73.54" y="29.69" pressure="0.94"/>
    <point x="67.9" y="35.9" pressure="0.79"/>
  </stroke>
  <stroke id="137" atlas="0" sx="629" sy="0" w="83" h="72" x="159" y="125" layer="0" colour="#9F6832" size="16.78">
    <point x="169.5" y="140.5" pressure="0.73"/>
    <point x="174.23" y="147.43" pressure="0.78"/>
    <point x="179.44" y="154.01" pressure="0.83"/>
    <point x="184.44" y="160.74" pressure="0.88"/>
    <point x="187.76" y="168.45" pressure="0.92"/>
    <point x="190.97" y="176.2" pressure="0.96"/>
    <point x="197.66" y="181.26" pressure="0.98"/>
    <point x="205.76" y="183.47" pressure="0.99"/>
    <point x="213.71" y="180.78" pressure="1.0"/>
    <point x="221.24" y="184.48" pressure="0.99"/>
    <point x="229.57" y="183.51" pressure="0.98"/>
    <point x="229.28" y="175.13" pressure="0.96"/>
    <point x="230.22" y="166.79" pressure="0.92"/>
    <point x="226.33" y="159.36" pressure="0.88"/>
    <point x="222.4" y="151.95" pressure="0.83"/>
    <point x="221.51" y="143.61" pressure="0.78"/>
    <point x="219.2" y="135.54" pressure="0.73"/>
  </stroke>
  <stroke id="138" atlas="0" sx="116" sy="143" w="57" h="50" x="7" y="190" layer="0" colour="#BA988A" size="16.78">
    <point x="53.5" y="219.5" pressure="0.75"/>
    <point x="46.48" y="214.91" pressure="0.85"/>
    <point x="43.78" y="206.96" pressure="0.93"/>
    <point x="35.94" y="203.97" pressure="0.98"/>
    <point x="27.8" y="201.95" pressure="1.0"/>
    <point x="21.81" y="207.83" pressure="0.98"/>
    <point x="19.69" y="215.94" pressure="0.93"/>
    <point x="18.33" y="224.22" pressure="0.85"/>
    <point x="19.15" y="232.57" pressure="0.75"/>
  </stroke>
  <stroke id="139" atlas="0" sx="648" sy="302" w="13" h="13" x="0" y="0" layer="0" colour="#9C8678" size="16.78">
    <point x="1.5" y="1.5" pressure="1.0"/>
  </stroke>
  <stroke id="140" atlas="0" sx="312" sy="195" w="42" h="41" x="17" y="88" layer="0" colour="#B58F78" size="16.78">
    <point x="47.5" y="117.5" pressure="0.79"/>
    <point x="46.31" y="109.19" pressure="0.94"/>
    <point x="43.69" y="101.22" pressure="1.0"/>
    <point x="35.34" y="100.43" pressure="0.94"/>
    <point x="27.99" y="104.48" pressure="0.79"/>
  </stroke>
  <stroke id="141" atlas="0" sx="1148" sy="239" w="44" h="31" x="276" y="117" layer="0" colour="#7C5F4A" size="16.78">
    <point x="287.5" y="136.5" pressure="0.79"/>
    <point x="293.59" y="130.73" pressure="0.94"/>
    <point x="301.81" y="129.05" pressure="1.0"/>
    <point x="309.99" y="130.92" pressure="0.94"/>
    <point x="318.19" y="132.67" pressure="0.79"/>
  </stroke>
  <stroke id="142" atlas="0" sx="285" sy="239" w="56" h="34" x="188" y="0" layer="0" colour="#694A31" size="16.78">
    <point x="199.5" y="5.5" pressure="0.78"/>
    <point x="207.86" y="6.17" pressure="0.91"/>
    <point x="214.49" y="11.31" pressure="0.99"/>
    <point x="219.59" y="17.98" pressure="0.99"/>
    <point x="227.86" y="16.58" pressure="0.91"/>
    <point x="232.78" y="23.38" pressure="0.78"/>
  </stroke>
  <stroke id="143" atlas="0" sx="114" sy="195" w="45" h="42" x="147" y="25" layer="0" colour="#815A3C" size="16.78">
    <point x="180.5" y="55.5" pressure="0.79"/>
    <point x="172.29" y="53.79" pressure="0.94"/>
    <point x="170.37" y="45.62" pressure="1.0"/>
    <point x="166.01" y="38.45" pressure="0.94"/>
    <point x="157.89" y="36.34" pressure="0.79"/>
  </stroke>
  <stroke id="144" atlas="0" sx="1045" sy="239" w="51" h="31" x="248" y="59" layer="0" colour="#A4918C" size="16.78">
    <point x="287.5" y="76.5" pressure="0.79"/>
    <point x="280.78" y="71.48" pressure="0.94"/>
    <point x="272.39" y="71.17" pressure="1.0"/>
    <point x="264.11" y="72.54" pressure="0.94"/>
    <point x="259.26" y="79.38" pressure="0.79"/>
  </stroke>
  <stroke id="145" atlas="0" sx="620" sy="195" w="39" h="40" x="67" y="162" layer="0" colour="#B28A70" size="16.78">
    <point x="94.5" y="173.5" pressure="0.79"/>
    <point x="86.11" y="173.71" pressure="0.94"/>
    <point x="78.81" y="177.84" pressure="1.0"/>
    <point x="82.23" y="185.5" pressure="0.94"/>
    <point x="88.74" y="190.8" pressure="0.79"/>
  </stroke>
  <stroke id="146" atlas="0" sx="430" sy="143" w="36" h="50" x="148" y="96" layer="0" colour="#B8917B" size="16.78">
    <point x="162.5" y="107.5" pressure="0.79"/>
    <point x="159.91" y="115.48" pressure="0.94"/>
    <point x="161.72" y="123.67" pressure="1.0"/>
    <point x="166.15" y="130.8" pressure="0.94"/>
    <point x="173.28" y="135.22" pressure="0.79"/>
  </stroke>
  <stroke id="147" atlas="0" sx="1328" sy="275" w="54" h="19" x="138" y="221" layer="0" colour="#8C6758" size="16.78">
    <point x="180.5" y="232.5" pressure="0.79"/>
    <point x="172.39" y="234.64" pressure="0.94"/>
    <point x="164.3" y="236.86" pressure="1.0"/>
    <point x="155.91" y="236.94" pressure="0.94"/>
    <point x="148.87" y="232.38" pressure="0.79"/>
  </stroke>
  <stroke id="148" atlas="0" sx="205" sy="195" w="42" h="42" x="266" y="149" layer="0" colour="#B5A09E" size="16.78">
    <point x="293.5" y="179.5" pressure="0.79"/>
    <point x="296.34" y="171.61" pressure="0.94"/>
    <point x="292.39" y="164.21" pressure="1.0"/>
    <point x="284.94" y="160.35" pressure="0.94"/>
    <point x="276.63" y="161.53" pressure="0.79"/>
  </stroke>
  <stroke id="149" atlas="0" sx="1021" sy="143" w="37" h="47" x="3" y="30" layer="0" colour="#9E7752" size="16.78">
    <point x="28.5" y="41.5" pressure="0.79"/>
    <point x="27.45" y="49.82" pressure="0.94"/>
    <point x="27.52" y="58.21" pressure="1.0"/>
    <point x="19.25" y="59.62" pressure="0.94"/>
    <point x="14.03" y="66.19" pressure="0.79"/>
  </stroke>
  <stroke id="150" atlas="0" sx="1466" sy="0" w="19" h="55" x="301" y="150" layer="0" colour="#B29A94" size="16.78">
    <point x="318.5" y="161.5" pressure="0.79"/>
    <point x="313.86" y="168.49" pressure="0.94"/>
    <point x="313.44" y="176.87" pressure="1.0"/>
    <point x="314.72" y="185.16" pressure="0.94"/>
    <point x="316.29" y="193.4" pressure="0.79"/>
  </stroke>
  <stroke id="151" atlas="0" sx="1128" sy="143" w="16" h="47" x="0" y="0" layer="0" colour="#977D70" size="16.78">
    <point x="4.5" y="35.5" pressure="0.79"/>
    <point x="2.88" y="27.27" pressure="0.94"/>
    <point x="3.36" y="18.89" pressure="1.0"/>
    <point x="2.62" y="10.53" pressure="0.94"/>
    <point x="4.49" y="2.36" pressure="0.79"/>
  </stroke>
  <stroke id="152" atlas="0" sx="748" sy="143" w="31" h="49" x="242" y="0" layer="0" colour="#A47D74" size="16.78">
    <point x="253.5" y="7.5" pressure="0.79"/>
    <point x="255.74" y="15.59" pressure="0.94"/>
    <point x="260.97" y="22.14" pressure="1.0"/>
    <point x="256.87" y="29.46" pressure="0.94"/>
    <point x="254.77" y="37.59" pressure="0.79"/>
  </stroke>
  <stroke id="153" atlas="0" sx="1145" sy="143" w="64" h="46" x="256" y="166" layer="0" colour="#A89390" size="16.78">
    <point x="266.5" y="176.5" pressure="0.75"/>
    <point x="273.47" y="181.17" pressure="0.84"/>
    <point x="279.72" y="186.77" pressure="0.91"/>
    <point x="286.61" y="191.56" pressure="0.97"/>
    <point x="294.51" y="194.36" pressure="1.0"/>
    <point x="300.8" y="188.81" pressure="1.0"/>
    <point x="305.09" y="181.59" pressure="0.97"/>
    <point x="312.98" y="184.43" pressure="0.91"/>
    <point x="314.31" y="192.72" pressure="0.84"/>
    <point x="314.13" y="201.1" pressure="0.75"/>
  </stroke>
  <stroke id="154" atlas="0" sx="951" sy="195" w="44" h="39" x="25" y="0" layer="0" colour="#AF8A79" size="16.78">
    <point x="57.5" y="5.5" pressure="0.79"/>
    <point x="51.41" y="11.27" pressure="0.94"/>
    <point x="51.16" y="19.66" pressure="1.0"/>
    <point x="44.09" y="24.19" pressure="0.94"/>
    <point x="36.38" y="27.48" pressure="0.79"/>
  </stroke>
  <stroke id="155" atlas="0" sx="1336" sy="143" w="38" h="46" x="26" y="77" layer="0" colour="#A77F62" size="16.78">
    <point x="52.5" y="111.5" pressure="0.79"/>
    <point x="50.02" y="103.48" pressure="0.94"/>
    <point x="49.19" y="95.14" pressure="1.0"/>
    <point x="43.35" y="89.11" pressure="0.94"/>
    <point x="37.26" y="94.87" pressure="0.79"/>
  </stroke>
  <stroke id="156" atlas="0" sx="1911" sy="195" w="40" h="36" x="73" y="180" layer="0" colour="#B68F72" size="16.78">
    <point x="96.5" y="191.5" pressure="0.79"/>
    <point x="101.4" y="198.31" pressure="0.94"/>
    <point x="94.87" y="203.57" pressure="1.0"/>
    <point x="89.41" y="197.2" pressure="0.94"/>
    <point x="84.06" y="190.73" pressure="0.79"/>
  </stroke>
  <stroke id="157" atlas="0" sx="128" sy="275" w="46" h="25" x="158" y="215" layer="0" colour="#8A6857" size="16.78">
    <point x="192.5" y="226.5" pressure="0.81"/>
    <point x="185.39" y="230.96" pressure="0.98"/>
    <point x="177.77" y="234.46" pressure="0.98"/>
    <point x="169.67" y="236.65" pressure="0.81"/>
  </stroke>
  <stroke id="158" atlas="0" sx="1681" sy="0" w="45" h="53" x="50" y="80" layer="0" colour="#8E613D" size="16.78">
    <point x="83.5" y="121.5" pressure="0.78"/>
    <point x="76.12" y="117.5" pressure="0.91"/>
    <point x="68.91" y="113.22" pressure="0.99"/>
    <point x="62.57" y="107.73" pressure="0.99"/>
    <point x="61.57" y="99.4" pressure="0.91"/>
    <point x="63.18" y="91.16" pressure="0.78"/>
  </stroke>
  <stroke id="159" atlas="0" sx="1762" sy="0" w="32" h="53" x="101" y="121" layer="0" colour="#986B41" size="16.78">
    <point x="112.5" y="132.5" pressure="0.79"/>
    <point x="118.29" y="138.57" pressure="0.94"/>
    <point x="120.84" y="146.57" pressure="1.0"/>
    <point x="121.38" y="154.94" pressure="0.94"/>
    <point x="117.98" y="162.61" pressure="0.79"/>
  </stroke>
  <stroke id="160" atlas="0" sx="1538" sy="195" w="48" h="37" x="271" y="84" layer="0" colour="#9B887D" size="16.78">
    <point x="282.5" y="95.5" pressure="0.79"/>
    <point x="290.87" y="96.06" pressure="0.94"/>
    <point x="291.82" y="104.4" pressure="1.0"/>
    <point x="299.69" y="107.3" pressure="0.94"/>
    <point x="307.78" y="109.52" pressure="0.79"/>
  </stroke>
  <stroke id="161" atlas="0" sx="878" sy="0" w="50" h="61" x="177" y="0" layer="0" colour="#745138" size="16.78">
    <point x="202.5" y="23.5" pressure="0.74"/>
    <point x="196.48" y="29.35" pressure="0.81"/>
    <point x="190.47" y="35.2" pressure="0.88"/>
    <point x="189.1" y="43.48" pressure="0.94"/>
    <point x="195.75" y="48.6" pressure="0.98"/>
    <point x="203.53" y="45.48" pressure="1.0"/>
    <point x="201.09" y="37.45" pressure="1.0"/>
    <point x="198.93" y="29.35" pressure="0.98"/>
    <point x="203.92" y="22.6" pressure="0.94"/>
    <point x="210.9" y="17.95" pressure="0.88"/>
    <point x="215.41" y="10.87" pressure="0.81"/>
    <point x="209.18" y="5.25" pressure="0.74"/>
  </stroke>
  <stroke id="162" atlas="0" sx="1441" sy="0" w="24" h="55" x="0" y="170" layer="0" colour="#947566" size="16.78">
    <point x="4.5" y="181.5" pressure="0.79"/>
    <point x="5.88" y="189.78" pressure="0.94"/>
    <point x="9.87" y="197.16" pressure="1.0"/>
    <point x="12.06" y="205.26" pressure="0.94"/>
    <point x="12.69" y="213.62" pressure="0.79"/>
  </stroke>
  <stroke id="163" atlas="0" sx="317" sy="143" w="38" h="50" x="97" y="170" layer="0" colour="#A77D5B" size="16.78">
    <point x="108.5" y="208.5" pressure="0.79"/>
    <point x="110.96" y="200.48" pressure="0.94"/>
    <point x="114.24" y="192.76" pressure="1.0"/>
    <point x="121.58" y="188.69" pressure="0.94"/>
    <point x="124.31" y="180.76" pressure="0.79"/>
  </stroke>
  <stroke id="164" atlas="0" sx="660" sy="239" w="47" h="33" x="119" y="56" layer="0" colour="#946035" size="16.78">
    <point x="154.5" y="67.5" pressure="0.79"/>
    <point x="151.03" y="75.14" pressure="0.94"/>
    <point x="142.94" y="77.35" pressure="1.0"/>
    <point x="136.4" y="72.1" pressure="0.94"/>
    <point x="129.94" y="66.74" pressure="0.79"/>
  </stroke>
  <stroke id="165" atlas="0" sx="527" sy="195" w="46" h="40" x="267" y="146" layer="0" colour="#A48F8A" size="16.78">
    <point x="300.5" y="174.5" pressure="0.79"/>
    <point x="300.69" y="166.11" pressure="0.94"/>
    <point x="293.59" y="161.65" pressure="1.0"/>
    <point x="285.97" y="158.14" pressure="0.94"/>
    <point x="277.66" y="159.28" pressure="0.79"/>
  </stroke>
  <stroke id="166" atlas="0" sx="467" sy="143" w="35" h="50" x="130" y="175" layer="0" colour="#B78354" size="16.78">
    <point x="153.5" y="186.5" pressure="0.79"/>
    <point x="146.09" y="190.43" pressure="0.94"/>
    <point x="143.64" y="198.45" pressure="1.0"/>
    <point x="141.87" y="206.65" pressure="0.94"/>
    <point x="145.25" y="214.34" pressure="0.79"/>
  </stroke>
  <stroke id="167" atlas="0" sx="821" sy="0" w="56" h="61" x="43" y="0" layer="0" colour="#957256" size="16.78">
    <point x="53.5" y="50.5" pressure="0.75"/>
    <point x="55.79" y="42.43" pressure="0.85"/>
    <point x="56.13" y="34.05" pressure="0.93"/>
    <point x="59.25" y="26.25" pressure="0.98"/>
    <point x="61.47" y="18.16" pressure="1.0"/>
    <point x="69.84" y="17.56" pressure="0.98"/>
    <point x="75.06" y="11.0" pressure="0.93"/>
    <point x="80.58" y="4.68" pressure="0.85"/>
    <point x="87.81" y="0.43" pressure="0.75"/>
  </stroke>
  <stroke id="168" atlas="0" sx="714" sy="143" w="33" h="49" x="194" y="59" layer="0" colour="#AE8564" size="16.78">
    <point x="215.5" y="70.5" pressure="0.79"/>
    <point x="209.32" y="76.17" pressure="0.94"/>
    <point x="213.98" y="83.15" pressure="1.0"/>
    <point x="207.91" y="88.94" pressure="0.94"/>
    <point x="204.74" y="96.71" pressure="0.79"/>
  </stroke>
  <stroke id="169" atlas="0" sx="1670" sy="195" w="34" h="37" x="155" y="0" layer="0" colour="#906C52" size="16.78">
    <point x="177.5" y="25.5" pressure="0.81"/>
    <point x="169.89" y="21.96" pressure="0.98"/>
    <point x="166.67" y="14.21" pressure="0.98"/>
    <point x="170.73" y="6.87" pressure="0.81"/>
  </stroke>
  <stroke id="170" atlas="0" sx="1179" sy="275" w="19" h="21" x="0" y="219" layer="0" colour="#997558" size="16.78">
    <point x="7.5" y="230.5" pressure="0.91"/>
    <point x="6.79" y="238.86" pressure="0.91"/>
  </stroke>
  <stroke id="171" atlas="0" sx="1295" sy="143" w="40" h="46" x="134" y="163" layer="0" colour="#BA947C" size="16.78">
    <point x="162.5" y="197.5" pressure="0.79"/>
    <point x="160.94" y="189.26" pressure="0.94"/>
    <point x="154.11" y="184.38" pressure="1.0"/>
    <point x="146.06" y="182.03" pressure="0.94"/>
    <point x="146.72" y="173.67" pressure="0.79"/>
  </stroke>
  <stroke id="172" atlas="0" sx="760" sy="0" w="60" h="62" x="108" y="150" layer="0" colour="#A7754A" size="16.78">
    <point x="118.5" y="201.5" pressure="0.75"/>
    <point x="121.13" y="193.53" pressure="0.84"/>
    <point x="128.32" y="189.22" pressure="0.91"/>
    <point x="128.6" y="180.83" pressure="0.97"/>
    <point x="126.43" y="172.73" pressure="1.0"/>
    <point x="131.57" y="166.1" pressure="1.0"/>
    <point x="139.04" y="162.29" pressure="0.97"/>
    <point x="145.4" y="167.77" pressure="0.91"/>
    <point x="153.72" y="168.85" pressure="0.84"/>
    <point x="157.24" y="176.46" pressure="0.75"/>
  </stroke>
  <stroke id="173" atlas="0" sx="1992" sy="195" w="36" h="36" x="134" y="0" layer="0" colour="#907058" size="16.78">
    <point x="147.5" y="2.5" pressure="0.79"/>
    <point x="146.93" y="10.87" pressure="0.94"/>
    <point x="145.98" y="19.21" pressure="1.0"/>
    <point x="152.36" y="24.66" pressure="0.94"/>
    <point x="158.68" y="19.15" pressure="0.79"/>
  </stroke>
  <stroke id="174" atlas="0" sx="1678" sy="143" w="47" h="44" x="164" y="160" layer="0" colour="#7B4117" size="16.78">
    <point x="175.5" y="171.5" pressure="0.79"/>
    <point x="179.37" y="178.94" pressure="0.94"/>
    <point x="185.82" y="184.31" pressure="1.0"/>
    <point x="192.38" y="189.54" pressure="0.94"/>
    <point x="200.15" y="192.71" pressure="0.79"/>
  </stroke>
  <stroke id="175" atlas="0" sx="1822" sy="195" w="44" h="36" x="125" y="2" layer="0" colour="#866248" size="16.78">
    <point x="136.5" y="16.5" pressure="0.79"/>
    <point x="143.91" y="20.43" pressure="0.94"/>
    <point x="149.92" y="26.29" pressure="1.0"/>
    <point x="156.86" y="21.57" pressure="0.94"/>
    <point x="158.01" y="13.26" pressure="0.79"/>
  </stroke>
  <stroke id="176" atlas="0" sx="788" sy="275" w="20" h="23" x="300" y="71" layer="0" colour="#634F48" size="16.78">
    <point x="311.5" y="82.5" pressure="0.91"/>
    <point x="319.89" y="82.3" pressure="0.91"/>
  </stroke>
  <stroke id="177" atlas="0" sx="0" sy="275" w="30" h="26" x="290" y="117" layer="0" colour="#866D60" size="16.78">
    <point x="301.5" y="128.5" pressure="0.85"/>
    <point x="309.68" y="130.35" pressure="1.0"/>
    <point x="317.89" y="132.1" pressure="0.85"/>
  </stroke>
  <stroke id="178" atlas="0" sx="1795" sy="0" w="38" h="52" x="175" y="138" layer="0" colour="#B4783C" size="16.78">
    <point x="186.5" y="149.5" pressure="0.79"/>
    <point x="191.32" y="156.37" pressure="0.94"/>
    <point x="193.88" y="164.36" pressure="1.0"/>
    <point x="196.31" y="172.39" pressure="0.94"/>
    <point x="201.94" y="178.61" pressure="0.79"/>
  </stroke>
  <stroke id="179" atlas="0" sx="895" sy="239" w="46" h="32" x="180" y="0" layer="0" colour="#68472E" size="16.78">
    <point x="191.5" y="1.5" pressure="0.79"/>
    <point x="195.12" y="9.07" pressure="0.94"/>
    <point x="201.31" y="14.73" pressure="1.0"/>
    <point x="207.15" y="20.76" pressure="0.94"/>
    <point x="215.22" y="18.47" pressure="0.79"/>
  </stroke>
  <stroke id="180" atlas="0" sx="397" sy="195" w="41" h="41" x="272" y="37" layer="0" colour="#775251" size="16.78">
    <point x="283.5" y="55.5" pressure="0.79"/>
    <point x="288.67" y="48.89" pressure="0.94"/>
    <point x="296.75" y="51.13" pressure="1.0"/>
    <point x="301.01" y="58.36" pressure="0.94"/>
    <point x="299.28" y="66.57" pressure="0.79"/>
  </stroke>
  <stroke id="181" atlas="0" sx="1379" sy="0" w="33" h="55" x="229" y="31" layer="0" colour="#A78467" size="16.78">
    <point x="250.5" y="74.5" pressure="0.78"/>
    <point x="245.25" y="67.95" pressure="0.91"/>
    <point x="241.42" y="60.49" pressure="0.99"/>
    <point x="248.04" y="55.35" pressure="0.99"/>
    <point x="244.3" y="47.84" pressure="0.91"/>
    <point x="250.07" y="41.75" pressure="0.78"/>
  </stroke>
  <stroke id="182" atlas="0" sx="865" sy="275" w="17" h="23" x="0" y="143" layer="0" colour="#9F7C65" size="16.78">
    <point x="5.5" y="154.5" pressure="1.0"/>
  </stroke>
  <stroke id="183" atlas="0" sx="1229" sy="239" w="33" h="31" x="167" y="0" layer="0" colour="#704E35" size="16.78">
    <point x="188.5" y="19.5" pressure="0.85"/>
    <point x="183.24" y="12.96" pressure="1.0"/>
    <point x="178.43" y="6.09" pressure="0.85"/>
  </stroke>
  <stroke id="184" atlas="0" sx="1428" sy="239" w="48" h="29" x="272" y="27" layer="0" colour="#7D6457" size="16.78">
    <point x="315.5" y="44.5" pressure="0.79"/>
    <point x="307.15" y="43.73" pressure="0.94"/>
    <point x="298.89" y="42.23" pressure="1.0"/>
    <point x="290.55" y="41.31" pressure="0.94"/>
    <point x="282.73" y="38.26" pressure="0.79"/>
  </stroke>
  <stroke id="185" atlas="0" sx="62" sy="143" w="29" h="51" x="185" y="80" layer="0" colour="#BC8E67" size="16.78">
    <point x="199.5" y="91.5" pressure="0.79"/>
    <point x="198.09" y="99.77" pressure="0.94"/>
    <point x="201.86" y="107.27" pressure="1.0"/>
    <point x="196.57" y="113.78" pressure="0.94"/>
    <point x="202.44" y="119.77" pressure="0.79"/>
  </stroke>
  <stroke id="186" atlas="0" sx="1031" sy="0" w="20" h="60" x="197" y="118" layer="1" colour="#A57140" size="8.4">
    <point x="207.5" y="171.5" pressure="0.74"/>
    <point x="208.49" y="167.42" pressure="0.81"/>
    <point x="208.65" y="163.22" pressure="0.87"/>
    <point x="208.5" y="159.02" pressure="0.92"/>
    <point x="209.17" y="154.88" pressure="0.97"/>
    <point x="210.65" y="150.94" pressure="0.99"/>
    <point x="210.21" y="146.77" pressure="1.0"/>
    <point x="209.44" y="142.64" pressure="0.99"/>
    <point x="208.12" y="138.65" pressure="0.97"/>
    <point x="207.82" y="134.46" pressure="0.92"/>
    <point x="208.77" y="130.37" pressure="0.87"/>
    <point x="205.33" y="127.96" pressure="0.81"/>
    <point x="202.95" y="124.49" pressure="0.74"/>
  </stroke>
  <stroke id="187" atlas="0" sx="980" sy="275" w="63" h="21" x="52" y="146" layer="1" colour="#9F7257" size="8.4">
    <point x="60.5" y="160.5" pressure="0.73"/>
    <point x="57.87" y="157.23" pressure="0.79"/>
    <point x="61.13" y="154.58" pressure="0.85"/>
    <point x="64.64" y="152.27" pressure="0.9"/>
    <point x="68.59" y="153.68" pressure="0.94"/>
    <point x="72.56" y="155.08" pressure="0.97"/>
    <point x="76.66" y="155.99" pressure="0.99"/>
    <point x="80.85" y="155.79" pressure="1.0"/>
    <point x="84.89" y="154.65" pressure="0.99"/>
    <point x="88.97" y="155.67" pressure="0.97"/>
    <point x="92.88" y="157.19" pressure="0.94"/>
    <point x="96.87" y="158.5" pressure="0.9"/>
    <point x="100.91" y="159.66" pressure="0.85"/>
    <point x="105.1" y="159.4" pressure="0.79"/>
    <point x="109.22" y="160.23" pressure="0.73"/>
  </stroke>
  <stroke id="188" atlas="0" sx="323" sy="275" w="18" h="25" x="267" y="215" layer="1" colour="#B9A395" size="8.4">
    <point x="273.5" y="237.5" pressure="0.79"/>
    <point x="275.18" y="233.65" pressure="0.94"/>
    <point x="275.71" y="229.49" pressure="1.0"/>
    <point x="277.81" y="225.85" pressure="0.94"/>
    <point x="278.76" y="221.76" pressure="0.79"/>
  </stroke>
  <stroke id="189" atlas="0" sx="1408" sy="302" w="13" h="8" x="254" y="0" layer="1" colour="#AA837F" size="8.4">
    <point x="260.5" y="1.5" pressure="1.0"/>
  </stroke>
  <stroke id="190" atlas="0" sx="1245" sy="275" w="26" h="20" x="187" y="220" layer="1" colour="#9B7B66" size="8.4">
    <point x="196.5" y="238.5" pressure="0.76"/>
    <point x="198.98" y="235.11" pressure="0.87"/>
    <point x="203.0" y="233.9" pressure="0.95"/>
    <point x="206.31" y="231.31" pressure="0.99"/>
    <point x="205.54" y="227.19" pressure="0.99"/>
    <point x="201.34" y="227.12" pressure="0.95"/>
    <point x="197.14" y="227.08" pressure="0.87"/>
    <point x="193.0" y="227.76" pressure="0.76"/>
  </stroke>
  <stroke id="191" atlas="0" sx="1481" sy="275" w="25" h="19" x="246" y="179" layer="1" colour="#795F4C" size="8.4">
    <point x="264.5" y="186.5" pressure="0.79"/>
    <point x="263.04" y="190.44" pressure="0.94"/>
    <point x="258.89" y="191.11" pressure="1.0"/>
    <point x="255.52" y="188.6" pressure="0.94"/>
    <point x="252.6" y="185.58" pressure="0.79"/>
  </stroke>
  <stroke id="192" atlas="0" sx="1263" sy="239" w="33" h="31" x="15" y="200" layer="1" colour="#BD9D90" size="8.4">
    <point x="38.5" y="216.5" pressure="0.74"/>
    <point x="41.17" y="213.26" pressure="0.82"/>
    <point x="41.0" y="209.06" pressure="0.9"/>
    <point x="36.9" y="208.16" pressure="0.95"/>
    <point x="32.73" y="207.6" pressure="0.99"/>
    <point x="28.58" y="206.99" pressure="1.0"/>
    <point x="24.68" y="208.56" pressure="0.99"/>
    <point x="24.87" y="212.75" pressure="0.95"/>
    <point x="23.35" y="216.67" pressure="0.9"/>
    <point x="22.35" y="220.75" pressure="0.82"/>
    <point x="21.67" y="224.89" pressure="0.74"/>
  </stroke>
  <stroke id="193" atlas="0" sx="769" sy="239" w="19" h="33" x="8" y="130" layer="1" colour="#9E795C" size="8.4">
    <point x="16.5" y="156.5" pressure="0.77"/>
    <point x="20.21" y="154.54" pressure="0.89"/>
    <point x="18.27" y="150.81" pressure="0.97"/>
    <point x="15.88" y="147.36" pressure="1.0"/>
    <point x="14.83" y="143.29" pressure="0.97"/>
    <point x="17.1" y="139.76" pressure="0.89"/>
    <point x="15.2" y="136.01" pressure="0.77"/>
  </stroke>
  <stroke id="194" atlas="0" sx="1158" sy="275" w="20" h="21" x="255" y="195" layer="1" colour="#8F745C" size="8.4">
    <point x="261.5" y="207.5" pressure="0.79"/>
    <point x="265.26" y="209.36" pressure="0.94"/>
    <point x="268.18" y="206.34" pressure="1.0"/>
    <point x="266.52" y="202.48" pressure="0.94"/>
    <point x="262.47" y="201.38" pressure="0.79"/>
  </stroke>
  <stroke id="195" atlas="0" sx="1109" sy="275" w="24" h="21" x="82" y="141" layer="1" colour="#80512C" size="8.4">
    <point x="98.5" y="147.5" pressure="0.79"/>
    <point x="99.71" y="151.52" pressure="0.94"/>
    <point x="96.83" y="154.59" pressure="1.0"/>
    <point x="92.64" y="154.42" pressure="0.94"/>
    <point x="88.57" y="153.38" pressure="0.79"/>
  </stroke>
  <stroke id="196" atlas="0" sx="1697" sy="239" w="27" h="28" x="34" y="161" layer="1" colour="#906248" size="8.4">
    <point x="54.5" y="182.5" pressure="0.78"/>
    <point x="50.83" y="180.45" pressure="0.91"/>
    <point x="48.02" y="177.34" pressure="0.99"/>
    <point x="45.85" y="173.74" pressure="0.99"/>
    <point x="44.11" y="169.92" pressure="0.91"/>
    <point x="40.49" y="167.78" pressure="0.78"/>
  </stroke>
  <stroke id="197" atlas="0" sx="150" sy="302" w="21" h="16" x="221" y="224" layer="1" colour="#9A806E" size="8.4">
    <point x="235.5" y="230.5" pressure="0.81"/>
    <point x="231.66" y="232.2" pressure="0.98"/>
    <point x="229.06" y="235.5" pressure="0.98"/>
    <point x="226.92" y="239.11" pressure="0.81"/>
  </stroke>
  <stroke id="198" atlas="0" sx="983" sy="239" w="32" h="32" x="245" y="61" layer="1" colour="#A17B57" size="8.4">
    <point x="255.5" y="67.5" pressure="0.75"/>
    <point x="254.48" y="71.57" pressure="0.85"/>
    <point x="251.58" y="74.61" pressure="0.93"/>
    <point x="254.3" y="77.81" pressure="0.98"/>
    <point x="258.45" y="78.41" pressure="1.0"/>
    <point x="261.96" y="80.72" pressure="0.98"/>
    <point x="265.93" y="82.11" pressure="0.93"/>
    <point x="270.08" y="82.7" pressure="0.85"/>
    <point x="269.65" y="86.87" pressure="0.75"/>
  </stroke>
  <stroke id="199" atlas="0" sx="708" sy="239" w="40" h="33" x="23" y="207" layer="1" colour="#BD9D90" size="8.4">
    <point x="32.5" y="213.5" pressure="0.73"/>
    <point x="31.36" y="217.54" pressure="0.79"/>
    <point x="30.02" y="221.52" pressure="0.85"/>
    <point x="30.24" y="225.72" pressure="0.9"/>
    <point x="34.31" y="226.78" pressure="0.94"/>
    <point x="36.54" y="223.22" pressure="0.97"/>
    <point x="40.72" y="222.86" pressure="0.99"/>
    <point x="44.79" y="221.8" pressure="1.0"/>
    <point x="48.96" y="222.25" pressure="0.99"/>
    <point x="53.16" y="222.16" pressure="0.97"/>
    <point x="56.09" y="225.18" pressure="0.94"/>
    <point x="53.12" y="228.15" pressure="0.9"/>
    <point x="51.47" y="232.01" pressure="0.85"/>
    <point x="53.11" y="235.88" pressure="0.79"/>
    <point x="56.82" y="237.84" pressure="0.73"/>
  </stroke>
  <stroke id="200" atlas="0" sx="703" sy="302" w="7" h="13" x="0" y="207" layer="1" colour="#784D2D" size="8.4">
    <point x="0.5" y="213.5" pressure="1.0"/>
  </stroke>
  <stroke id="201" atlas="0" sx="92" sy="143" w="23" h="51" x="186" y="132" layer="1" colour="#C28A52" size="8.4">
    <point x="194.5" y="138.5" pressure="0.74"/>
    <point x="192.74" y="142.31" pressure="0.82"/>
    <point x="193.05" y="146.5" pressure="0.9"/>
    <point x="192.44" y="150.66" pressure="0.95"/>
    <point x="194.01" y="154.56" pressure="0.99"/>
    <point x="195.39" y="158.52" pressure="1.0"/>
    <point x="196.0" y="162.68" pressure="0.99"/>
    <point x="196.7" y="166.82" pressure="0.95"/>
    <point x="197.65" y="170.91" pressure="0.9"/>
    <point x="199.58" y="174.64" pressure="0.82"/>
    <point x="203.09" y="176.94" pressure="0.74"/>
  </stroke>
  <stroke id="202" atlas="0" sx="1422" sy="302" w="13" h="8" x="119" y="232" layer="1" colour="#9D7866" size="8.4">
    <point x="125.5" y="238.5" pressure="1.0"/>
  </stroke>
  <stroke id="203" atlas="0" sx="302" sy="275" w="20" h="25" x="110" y="62" layer="1" colour="#3A3639" size="8.4">
    <point x="117.5" y="80.5" pressure="0.79"/>
    <point x="118.35" y="76.39" pressure="0.94"/>
    <point x="116.9" y="72.45" pressure="1.0"/>
    <point x="119.08" y="68.86" pressure="0.94"/>
    <point x="123.24" y="69.41" pressure="0.79"/>
  </stroke>
  <stroke id="204" atlas="0" sx="1533" sy="302" w="13" h="7" x="217" y="0" layer="1" colour="#9B734D" size="8.4">
    <point x="223.5" y="0.5" pressure="1.0"/>
  </stroke>
  <stroke id="205" atlas="0" sx="1781" sy="275" w="35" h="17" x="202" y="223" layer="1" colour="#927159" size="8.4">
    <point x="208.5" y="239.5" pressure="0.76"/>
    <point x="208.77" y="235.31" pressure="0.87"/>
    <point x="211.71" y="232.31" pressure="0.95"/>
    <point x="215.29" y="230.11" pressure="0.99"/>
    <point x="219.39" y="231.03" pressure="0.99"/>
    <point x="223.59" y="231.01" pressure="0.95"/>
    <point x="227.65" y="229.93" pressure="0.87"/>
    <point x="231.24" y="232.11" pressure="0.76"/>
  </stroke>
  <stroke id="206" atlas="0" sx="928" sy="275" w="27" h="22" x="253" y="87" layer="1" colour="#946946" size="8.4">
    <point x="259.5" y="93.5" pressure="0.78"/>
    <point x="261.11" y="97.38" pressure="0.91"/>
    <point x="263.97" y="100.46" pressure="0.99"/>
    <point x="267.4" y="98.03" pressure="0.99"/>
    <point x="271.47" y="99.03" pressure="0.91"/>
    <point x="274.09" y="102.32" pressure="0.78"/>
  </stroke>
  <stroke id="207" atlas="0" sx="127" sy="302" w="22" h="16" x="298" y="63" layer="1" colour="#7A665C" size="8.4">
    <point x="304.5" y="72.5" pressure="0.81"/>
    <point x="307.96" y="70.13" pressure="0.98"/>
    <point x="312.09" y="69.36" pressure="0.98"/>
    <point x="316.29" y="69.38" pressure="0.81"/>
  </stroke>
  <stroke id="208" atlas="0" sx="1948" sy="239" w="19" h="27" x="170" y="78" layer="1" colour="#9D775C" size="8.4">
    <point x="177.5" y="84.5" pressure="0.79"/>
    <point x="176.86" y="88.65" pressure="0.94"/>
    <point x="178.33" y="92.59" pressure="1.0"/>
    <point x="179.1" y="96.71" pressure="0.94"/>
    <point x="182.94" y="98.43" pressure="0.79"/>
  </stroke>
  <stroke id="209" atlas="0" sx="96" sy="275" w="15" h="26" x="0" y="196" layer="1" colour="#7B553B" size="8.4">
    <point x="0.5" y="202.5" pressure="0.79"/>
    <point x="4.36" y="204.16" pressure="0.94"/>
    <point x="7.32" y="207.13" pressure="1.0"/>
    <point x="7.85" y="211.3" pressure="0.94"/>
    <point x="6.46" y="215.26" pressure="0.79"/>
  </stroke>
  <stroke id="210" atlas="0" sx="1519" sy="239" w="24" h="29" x="74" y="84" layer="1" colour="#C09572" size="8.4">
    <point x="80.5" y="90.5" pressure="0.78"/>
    <point x="82.5" y="94.19" pressure="0.91"/>
    <point x="86.62" y="95.01" pressure="0.99"/>
    <point x="88.05" y="98.96" pressure="0.99"/>
    <point x="89.9" y="102.73" pressure="0.91"/>
    <point x="91.82" y="106.47" pressure="0.78"/>
  </stroke>
  <stroke id="211" atlas="0" sx="670" sy="275" w="23" h="23" x="119" y="114" layer="1" colour="#B18155" size="8.4">
    <point x="125.5" y="129.5" pressure="0.79"/>
    <point x="129.67" y="130.03" pressure="0.94"/>
    <point x="133.67" y="128.74" pressure="1.0"/>
    <point x="135.55" y="124.99" pressure="0.94"/>
    <point x="135.58" y="120.79" pressure="0.79"/>
  </stroke>
  <stroke id="212" atlas="0" sx="1674" sy="275" w="28" h="18" x="39" y="66" layer="1" colour="#83522F" size="8.4">
    <point x="60.5" y="72.5" pressure="0.79"/>
    <point x="56.33" y="73.0" pressure="0.94"/>
    <point x="53.33" y="75.94" pressure="1.0"/>
    <point x="49.33" y="77.23" pressure="0.94"/>
    <point x="45.17" y="77.78" pressure="0.79"/>
  </stroke>
  <stroke id="213" atlas="0" sx="287" sy="195" w="24" h="42" x="39" y="87" layer="1" colour="#A98167" size="8.4">
    <point x="56.5" y="122.5" pressure="0.75"/>
    <point x="55.4" y="118.45" pressure="0.85"/>
    <point x="53.75" y="114.59" pressure="0.93"/>
    <point x="51.92" y="110.8" pressure="0.98"/>
    <point x="50.96" y="106.71" pressure="1.0"/>
    <point x="50.05" y="102.61" pressure="0.98"/>
    <point x="49.59" y="98.44" pressure="0.93"/>
    <point x="49.15" y="94.26" pressure="0.85"/>
    <point x="45.02" y="93.5" pressure="0.75"/>
  </stroke>
  <stroke id="214" atlas="0" sx="1199" sy="275" w="45" h="20" x="275" y="109" layer="1" colour="#C3ABA6" size="8.4">
    <point x="281.5" y="115.5" pressure="0.75"/>
    <point x="285.51" y="116.76" pressure="0.84"/>
    <point x="289.62" y="117.61" pressure="0.91"/>
    <point x="293.8" y="117.98" pressure="0.97"/>
    <point x="297.99" y="118.35" pressure="1.0"/>
    <point x="302.15" y="118.94" pressure="1.0"/>
    <point x="306.28" y="119.68" pressure="0.97"/>
    <point x="310.37" y="120.65" pressure="0.91"/>
    <point x="314.42" y="121.74" pressure="0.84"/>
    <point x="318.53" y="122.6" pressure="0.75"/>
  </stroke>
  <stroke id="215" atlas="0" sx="766" sy="275" w="21" h="23" x="4" y="11" layer="1" colour="#784F30" size="8.4">
    <point x="18.5" y="26.5" pressure="0.79"/>
    <point x="14.41" y="27.45" pressure="0.94"/>
    <point x="10.8" y="25.29" pressure="1.0"/>
    <point x="11.58" y="21.17" pressure="0.94"/>
    <point x="12.68" y="17.11" pressure="0.79"/>
  </stroke>
  <stroke id="216" atlas="0" sx="1412" sy="143" w="47" h="45" x="84" y="121" layer="1" colour="#946643" size="8.4">
    <point x="90.5" y="127.5" pressure="0.73"/>
    <point x="92.21" y="131.34" pressure="0.8"/>
    <point x="93.95" y="135.16" pressure="0.86"/>
    <point x="98.11" y="135.72" pressure="0.91"/>
    <point x="102.24" y="134.94" pressure="0.95"/>
    <point x="106.25" y="136.18" pressure="0.98"/>
    <point x="110.22" y="137.55" pressure="1.0"/>
    <point x="113.16" y="140.56" pressure="1.0"/>
    <point x="113.93" y="144.69" pressure="0.98"/>
    <point x="117.53" y="146.85" pressure="0.95"/>
    <point x="120.47" y="149.85" pressure="0.91"/>
    <point x="121.64" y="153.88" pressure="0.86"/>
    <point x="124.88" y="156.56" pressure="0.8"/>
    <point x="122.85" y="160.23" pressure="0.73"/>
  </stroke>
  <stroke id="217" atlas="0" sx="780" sy="143" w="19" h="49" x="176" y="15" layer="1" colour="#906B4E" size="8.4">
    <point x="188.5" y="57.5" pressure="0.75"/>
    <point x="188.17" y="53.31" pressure="0.84"/>
    <point x="187.4" y="49.18" pressure="0.91"/>
    <point x="186.7" y="45.04" pressure="0.97"/>
    <point x="184.88" y="41.26" pressure="1.0"/>
    <point x="184.0" y="37.15" pressure="1.0"/>
    <point x="185.44" y="33.21" pressure="0.97"/>
    <point x="186.03" y="29.05" pressure="0.91"/>
    <point x="184.71" y="25.06" pressure="0.84"/>
    <point x="182.71" y="21.37" pressure="0.75"/>
  </stroke>
  <stroke id="218" atlas="0" sx="1507" sy="275" w="24" h="19" x="27" y="163" layer="1" colour="#A17C65" size="8.4">
    <point x="33.5" y="173.5" pressure="0.79"/>
    <point x="34.89" y="169.54" pressure="0.94"/>
    <point x="38.92" y="170.69" pressure="1.0"/>
    <point x="42.87" y="172.15" pressure="0.94"/>
    <point x="45.11" y="175.7" pressure="0.79"/>
  </stroke>
  <stroke id="219" atlas="0" sx="1294" sy="275" w="20" h="20" x="247" y="204" layer="1" colour="#846953" size="8.4">
    <point x="254.5" y="210.5" pressure="0.79"/>
    <point x="258.7" y="210.47" pressure="0.94"/>
    <point x="260.7" y="214.16" pressure="1.0"/>
    <point x="257.16" y="216.43" pressure="0.94"/>
    <point x="253.28" y="218.03" pressure="0.79"/>
  </stroke>
  <stroke id="220" atlas="0" sx="430" sy="275" w="23" h="24" x="130" y="164" layer="1" colour="#844F24" size="8.4">
    <point x="136.5" y="173.5" pressure="0.77"/>
    <point x="139.1" y="170.2" pressure="0.89"/>
    <point x="142.84" y="172.1" pressure="0.97"/>
    <point x="145.79" y="175.1" pressure="1.0"/>
    <point x="143.7" y="178.74" pressure="0.97"/>
    <point x="140.26" y="181.15" pressure="0.89"/>
    <point x="136.36" y="179.58" pressure="0.77"/>
  </stroke>
  <stroke id="221" atlas="0" sx="1272" sy="275" w="21" h="20" x="108" y="78" layer="1" colour="#0E0E0A" size="8.4">
    <point x="114.5" y="91.5" pressure="0.79"/>
    <point x="115.36" y="87.39" pressure="0.94"/>
    <point x="118.71" y="84.85" pressure="1.0"/>
    <point x="122.55" y="86.55" pressure="0.94"/>
    <point x="122.04" y="90.72" pressure="0.79"/>
  </stroke>
  <stroke id="222" atlas="0" sx="500" sy="275" w="20" h="24" x="123" y="112" layer="1" colour="#A87449" size="8.4">
    <point x="132.5" y="129.5" pressure="0.79"/>
    <point x="134.88" y="126.04" pressure="0.94"/>
    <point x="136.32" y="122.09" pressure="1.0"/>
    <point x="133.56" y="118.93" pressure="0.94"/>
    <point x="129.38" y="119.4" pressure="0.79"/>
  </stroke>
  <stroke id="223" atlas="0" sx="396" sy="275" w="33" h="24" x="221" y="188" layer="1" colour="#9F836D" size="8.4">
    <point x="246.5" y="194.5" pressure="0.75"/>
    <point x="247.79" y="198.5" pressure="0.85"/>
    <point x="244.13" y="200.55" pressure="0.93"/>
    <point x="240.34" y="202.36" pressure="0.98"/>
    <point x="237.8" y="205.71" pressure="1.0"/>
    <point x="234.42" y="203.21" pressure="0.98"/>
    <point x="233.65" y="199.09" pressure="0.93"/>
    <point x="230.29" y="196.56" pressure="0.85"/>
    <point x="227.48" y="199.68" pressure="0.75"/>
  </stroke>
  <stroke id="224" atlas="0" sx="493" sy="239" w="47" h="34" x="210" y="84" layer="1" colour="#6D4925" size="8.4">
    <point x="250.5" y="99.5" pressure="0.74"/>
    <point x="248.75" y="95.68" pressure="0.81"/>
    <point x="245.71" y="92.78" pressure="0.87"/>
    <point x="242.14" y="90.57" pressure="0.92"/>
    <point x="238.02" y="91.41" pressure="0.97"/>
    <point x="233.9" y="90.6" pressure="0.99"/>
    <point x="229.93" y="91.98" pressure="1.0"/>
    <point x="226.65" y="94.59" pressure="0.99"/>
    <point x="223.63" y="97.52" pressure="0.97"/>
    <point x="220.87" y="100.68" pressure="0.92"/>
    <point x="218.6" y="104.22" pressure="0.87"/>
    <point x="217.08" y="108.13" pressure="0.81"/>
    <point x="216.25" y="112.25" pressure="0.74"/>
  </stroke>
  <stroke id="225" atlas="0" sx="694" sy="275" w="23" h="23" x="270" y="74" layer="1" colour="#AC9C8E" size="8.4">
    <point x="278.5" y="80.5" pressure="0.79"/>
    <point x="276.89" y="84.38" pressure="0.94"/>
    <point x="278.81" y="88.12" pressure="1.0"/>
    <point x="282.43" y="90.24" pressure="0.94"/>
    <point x="286.6" y="90.71" pressure="0.79"/>
  </stroke>
  <stroke id="226" atlas="0" sx="478" sy="275" w="21" h="24" x="0" y="81" layer="1" colour="#673E21" size="8.4">
    <point x="14.5" y="97.5" pressure="0.79"/>
    <point x="10.33" y="98.02" pressure="0.94"/>
    <point x="7.14" y="95.29" pressure="1.0"/>
    <point x="6.26" y="91.18" pressure="0.94"/>
    <point x="8.26" y="87.49" pressure="0.79"/>
  </stroke>
  <stroke id="227" atlas="0" sx="454" sy="275" w="23" h="24" x="235" y="144" layer="1" colour="#805737" size="8.4">
    <point x="241.5" y="161.5" pressure="0.79"/>
    <point x="243.6" y="157.86" pressure="0.94"/>
    <point x="247.8" y="157.73" pressure="1.0"/>
    <point x="250.46" y="154.48" pressure="0.94"/>
    <point x="251.99" y="150.57" pressure="0.79"/>
  </stroke>
  <stroke id="228" atlas="0" sx="456" sy="302" w="27" h="14" x="231" y="0" layer="1" colour="#9B7764" size="8.4">
    <point x="237.5" y="1.5" pressure="0.79"/>
    <point x="239.97" y="4.9" pressure="0.94"/>
    <point x="244.16" y="4.62" pressure="1.0"/>
    <point x="248.2" y="5.75" pressure="0.94"/>
    <point x="251.73" y="8.02" pressure="0.79"/>
  </stroke>
  <stroke id="229" atlas="0" sx="541" sy="239" w="42" h="34" x="6" y="66" layer="1" colour="#71482B" size="8.4">
    <point x="12.5" y="93.5" pressure="0.75"/>
    <point x="16.7" y="93.3" pressure="0.84"/>
    <point x="20.32" y="91.17" pressure="0.91"/>
    <point x="22.72" y="87.72" pressure="0.97"/>
    <point x="25.82" y="84.89" pressure="1.0"/>
    <point x="29.34" y="82.61" pressure="1.0"/>
    <point x="33.24" y="81.03" pressure="0.97"/>
    <point x="36.94" y="79.04" pressure="0.91"/>
    <point x="38.94" y="75.35" pressure="0.84"/>
    <point x="41.63" y="72.12" pressure="0.75"/>
  </stroke>
  <stroke id="230" atlas="0" sx="718" sy="275" w="23" h="23" x="297" y="72" layer="1" colour="#604E47" size="8.4">
    <point x="303.5" y="88.5" pressure="0.78"/>
    <point x="305.19" y="84.66" pressure="0.91"/>
    <point x="307.91" y="81.46" pressure="0.99"/>
    <point x="311.19" y="78.83" pressure="0.99"/>
    <point x="315.38" y="78.5" pressure="0.91"/>
    <point x="319.11" y="80.42" pressure="0.78"/>
  </stroke>
  <stroke id="231" atlas="0" sx="612" sy="275" w="28" h="23" x="248" y="31" layer="1" colour="#9F674F" size="8.4">
    <point x="269.5" y="39.5" pressure="0.77"/>
    <point x="266.34" y="42.26" pressure="0.89"/>
    <point x="264.2" y="45.88" pressure="0.97"/>
    <point x="260.42" y="47.71" pressure="1.0"/>
    <point x="257.03" y="45.24" pressure="0.97"/>
    <point x="254.7" y="41.74" pressure="0.89"/>
    <point x="254.31" y="37.56" pressure="0.77"/>
  </stroke>
  <stroke id="232" atlas="0" sx="610" sy="239" w="49" h="33" x="12" y="74" layer="1" colour="#9A6B47" size="8.4">
    <point x="54.5" y="86.5" pressure="0.74"/>
    <point x="51.91" y="83.19" pressure="0.81"/>
    <point x="48.9" y="80.26" pressure="0.88"/>
    <point x="44.76" y="80.92" pressure="0.94"/>
    <point x="41.28" y="83.28" pressure="0.98"/>
    <point x="38.75" y="86.63" pressure="1.0"/>
    <point x="36.09" y="89.88" pressure="1.0"/>
    <point x="33.2" y="92.93" pressure="0.98"/>
    <point x="29.92" y="95.55" pressure="0.94"/>
    <point x="25.92" y="96.85" pressure="0.88"/>
    <point x="22.19" y="98.77" pressure="0.81"/>
    <point x="18.6" y="100.95" pressure="0.74"/>
  </stroke>
  <stroke id="233" atlas="0" sx="1121" sy="302" w="13" h="10" x="22" y="230" layer="1" colour="#B79789" size="8.4">
    <point x="28.5" y="236.5" pressure="1.0"/>
  </stroke>
  <stroke id="234" atlas="0" sx="1297" sy="239" w="21" h="31" x="263" y="209" layer="1" colour="#BDA598" size="8.4">
    <point x="269.5" y="237.5" pressure="0.77"/>
    <point x="270.85" y="233.52" pressure="0.89"/>
    <point x="273.28" y="230.1" pressure="0.97"/>
    <point x="274.35" y="226.04" pressure="1.0"/>
    <point x="276.71" y="222.56" pressure="0.97"/>
    <point x="276.78" y="218.36" pressure="0.89"/>
    <point x="273.62" y="215.6" pressure="0.77"/>
  </stroke>
  <stroke id="235" atlas="0" sx="1968" sy="239" w="12" h="27" x="0" y="59" layer="1" colour="#A38A81" size="8.4">
    <point x="0.5" y="79.5" pressure="0.79"/>
    <point x="4.09" y="77.32" pressure="0.94"/>
    <point x="5.04" y="73.23" pressure="1.0"/>
    <point x="5.23" y="69.03" pressure="0.94"/>
    <point x="4.4" y="64.91" pressure="0.79"/>
  </stroke>
  <stroke id="236" atlas="0" sx="1547" sy="302" w="13" h="7" x="111" y="233" layer="1" colour="#A27D6C" size="8.4">
    <point x="117.5" y="239.5" pressure="1.0"/>
  </stroke>
  <stroke id="237" atlas="0" sx="59" sy="275" w="19" h="26" x="245" y="57" layer="1" colour="#A07A56" size="8.4">
    <point x="254.5" y="63.5" pressure="0.79"/>
    <point x="253.68" y="67.62" pressure="0.94"/>
    <point x="256.96" y="70.25" pressure="1.0"/>
    <point x="254.85" y="73.88" pressure="0.94"/>
    <point x="251.62" y="76.56" pressure="0.79"/>
  </stroke>
  <stroke id="238" atlas="0" sx="1134" sy="275" w="23" h="21" x="7" y="10" layer="1" colour="#755137" size="8.4">
    <point x="13.5" y="24.5" pressure="0.79"/>
    <point x="13.21" y="20.31" pressure="0.94"/>
    <point x="15.4" y="16.73" pressure="1.0"/>
    <point x="19.5" y="17.61" pressure="0.94"/>
    <point x="23.3" y="15.81" pressure="0.79"/>
  </stroke>
  <stroke id="239" atlas="0" sx="426" sy="302" w="29" h="14" x="189" y="220" layer="1" colour="#926F55" size="8.4">
    <point x="211.5" y="226.5" pressure="0.79"/>
    <point x="207.39" y="227.37" pressure="0.94"/>
    <point x="203.19" y="227.5" pressure="1.0"/>
    <point x="199.0" y="227.32" pressure="0.94"/>
    <point x="194.82" y="227.8" pressure="0.79"/>
  </stroke>
  <stroke id="240" atlas="0" sx="540" sy="275" w="17" h="24" x="157" y="0" layer="1" colour="#644936" size="8.4">
    <point x="163.5" y="2.5" pressure="0.79"/>
    <point x="165.08" y="6.39" pressure="0.94"/>
    <point x="167.04" y="10.11" pressure="1.0"/>
    <point x="166.82" y="14.3" pressure="0.94"/>
    <point x="164.55" y="17.83" pressure="0.79"/>
  </stroke>
  <stroke id="241" atlas="0" sx="1083" sy="275" w="25" h="21" x="212" y="20" layer="1" colour="#845E3F" size="8.4">
    <point x="230.5" y="33.5" pressure="0.79"/>
    <point x="226.34" y="34.1" pressure="0.94"/>
    <point x="222.32" y="32.91" pressure="1.0"/>
    <point x="218.73" y="30.73" pressure="0.94"/>
    <point x="219.43" y="26.59" pressure="0.79"/>
  </stroke>
  <stroke id="242" atlas="0" sx="1544" sy="239" w="24" h="29" x="266" y="6" layer="1" colour="#A17172" size="8.4">
    <point x="272.5" y="14.5" pressure="0.76"/>
    <point x="276.46" y="13.11" pressure="0.87"/>
    <point x="280.66" y="13.09" pressure="0.95"/>
    <point x="283.2" y="16.44" pressure="0.99"/>
    <point x="280.44" y="19.6" pressure="0.99"/>
    <point x="277.46" y="22.56" pressure="0.95"/>
    <point x="274.71" y="25.74" pressure="0.87"/>
    <point x="271.84" y="28.8" pressure="0.76"/>
  </stroke>
  <stroke id="243" atlas="0" sx="575" sy="275" w="36" h="23" x="53" y="158" layer="1" colour="#AC826D" size="8.4">
    <point x="80.5" y="164.5" pressure="0.75"/>
    <point x="82.8" y="168.02" pressure="0.85"/>
    <point x="79.41" y="170.5" pressure="0.93"/>
    <point x="75.65" y="172.37" pressure="0.98"/>
    <point x="72.19" y="174.75" pressure="1.0"/>
    <point x="69.11" y="171.9" pressure="0.98"/>
    <point x="65.89" y="174.6" pressure="0.93"/>
    <point x="62.05" y="172.9" pressure="0.85"/>
    <point x="59.36" y="169.67" pressure="0.75"/>
  </stroke>
  <stroke id="244" atlas="0" sx="747" sy="0" w="12" h="65" x="0" y="12" layer="1" colour="#A58D82" size="8.4">
    <point x="1.5" y="70.5" pressure="0.73"/>
    <point x="0.52" y="66.42" pressure="0.8"/>
    <point x="2.55" y="62.74" pressure="0.86"/>
    <point x="4.25" y="58.9" pressure="0.91"/>
    <point x="5.34" y="54.84" pressure="0.95"/>
    <point x="4.22" y="50.79" pressure="0.98"/>
    <point x="4.35" y="46.59" pressure="1.0"/>
    <point x="4.85" y="42.42" pressure="1.0"/>
    <point x="4.73" y="38.23" pressure="0.98"/>
    <point x="3.67" y="34.16" pressure="0.95"/>
    <point x="2.52" y="30.12" pressure="0.91"/>
    <point x="2.44" y="25.92" pressure="0.86"/>
    <point x="2.98" y="21.76" pressure="0.8"/>
    <point x="1.73" y="17.75" pressure="0.73"/>
  </stroke>
  <stroke id="245" atlas="0" sx="828" sy="275" w="18" h="23" x="300" y="84" layer="1" colour="#584540" size="8.4">
    <point x="307.5" y="90.5" pressure="0.79"/>
    <point x="311.36" y="92.16" pressure="0.94"/>
    <point x="311.16" y="96.36" pressure="1.0"/>
    <point x="310.43" y="100.49" pressure="0.94"/>
    <point x="306.24" y="100.7" pressure="0.79"/>
  </stroke>
  <stroke id="246" atlas="0" sx="280" sy="275" w="21" h="25" x="124" y="135" layer="1" colour="#9E734A" size="8.4">
    <point x="130.5" y="153.5" pressure="0.79"/>
    <point x="133.91" y="151.04" pressure="0.94"/>
    <point x="137.73" y="149.31" pressure="1.0"/>
    <point x="138.63" y="145.2" pressure="0.94"/>
    <point x="137.8" y="141.09" pressure="0.79"/>
  </stroke>
  <stroke id="247" atlas="0" sx="662" sy="302" w="10" h="13" x="310" y="66" layer="1" colour="#7A645A" size="8.4">
    <point x="316.5" y="72.5" pressure="1.0"/>
  </stroke>
  <stroke id="248" atlas="0" sx="584" sy="239" w="25" h="34" x="133" y="116" layer="1" colour="#74431E" size="8.4">
    <point x="151.5" y="143.5" pressure="0.77"/>
    <point x="149.27" y="139.94" pressure="0.89"/>
    <point x="147.13" y="136.32" pressure="0.97"/>
    <point x="146.09" y="132.26" pressure="1.0"/>
    <point x="144.47" y="128.38" pressure="0.97"/>
    <point x="141.12" y="125.84" pressure="0.89"/>
    <point x="139.75" y="121.87" pressure="0.77"/>
  </stroke>
  <stroke id="249" atlas="0" sx="1016" sy="239" w="28" h="32" x="226" y="163" layer="1" colour="#9A7D65" size="8.4">
    <point x="247.5" y="188.5" pressure="0.75"/>
    <point x="243.3" y="188.55" pressure="0.85"/>
    <point x="239.68" y="186.42" pressure="0.93"/>
    <point x="236.09" y="184.25" pressure="0.98"/>
    <point x="237.05" y="180.16" pressure="1.0"/>
    <point x="233.21" y="178.45" pressure="0.98"/>
    <point x="234.04" y="174.33" pressure="0.93"/>
    <point x="236.82" y="171.18" pressure="0.85"/>
    <point x="240.54" y="169.23" pressure="0.75"/>
  </stroke>
  <stroke id="250" atlas="0" sx="1420" sy="275" w="33" h="19" x="287" y="139" layer="2" colour="#7C6153" size="4.2">
    <point x="318.5" y="143.5" pressure="0.73"/>
    <point x="316.57" y="144.33" pressure="0.78"/>
    <point x="314.91" y="145.61" pressure="0.83"/>
    <point x="313.24" y="146.89" pressure="0.88"/>
    <point x="311.61" y="148.21" pressure="0.92"/>
    <point x="309.93" y="149.47" pressure="0.96"/>
    <point x="308.08" y="150.47" pressure="0.98"/>
    <point x="306.27" y="151.54" pressure="0.99"/>
    <point x="304.57" y="152.77" pressure="1.0"/>
    <point x="302.47" y="152.73" pressure="0.99"/>
    <point x="301.56" y="150.84" pressure="0.98"/>
    <point x="300.73" y="148.9" pressure="0.96"/>
    <point x="299.05" y="147.65" pressure="0.92"/>
    <point x="297.26" y="146.55" pressure="0.88"/>
    <point x="295.55" y="145.33" pressure="0.83"/>
    <point x="293.45" y="145.27" pressure="0.78"/>
    <point x="291.77" y="146.53" pressure="0.73"/>
  </stroke>
  <stroke id="251" atlas="0" sx="1569" sy="239" w="23" h="29" x="171" y="176" layer="2" colour="#74260F" size="4.2">
    <point x="188.5" y="200.5" pressure="0.73"/>
    <point x="189.71" y="198.78" pressure="0.78"/>
    <point x="188.52" y="197.05" pressure="0.83"/>
    <point x="189.64" y="195.28" pressure="0.88"/>
    <point x="189.0" y="193.28" pressure="0.92"/>
    <point x="188.09" y="191.38" pressure="0.96"/>
    <point x="186.19" y="190.51" pressure="0.98"/>
    <point x="184.23" y="189.75" pressure="0.99"/>
    <point x="182.26" y="189.01" pressure="1.0"/>
    <point x="180.28" y="188.32" pressure="0.99"/>
    <point x="178.23" y="187.85" pressure="0.98"/>
    <point x="176.28" y="187.09" pressure="0.96"/>
    <point x="175.9" y="185.02" pressure="0.92"/>
    <point x="177.52" y="183.69" pressure="0.88"/>
    <point x="178.92" y="182.12" pressure="0.83"/>
    <point x="180.4" y="180.63" pressure="0.78"/>
    <point x="182.39" y="181.3" pressure="0.73"/>
  </stroke>
  <stroke id="252" atlas="0" sx="577" sy="302" w="20" h="13" x="76" y="54" layer="2" colour="#A88065" size="4.2">
    <point x="91.5" y="58.5" pressure="0.77"/>
    <point x="89.87" y="59.83" pressure="0.89"/>
    <point x="88.04" y="60.86" pressure="0.97"/>
    <point x="86.12" y="61.7" pressure="1.0"/>
    <point x="84.02" y="61.71" pressure="0.97"/>
    <point x="81.93" y="61.93" pressure="0.89"/>
    <point x="79.94" y="62.58" pressure="0.77"/>
  </stroke>
  <stroke id="253" atlas="0" sx="949" sy="302" w="16" h="11" x="37" y="117" layer="2" colour="#BA957E" size="4.2">
    <point x="41.5" y="122.5" pressure="0.79"/>
    <point x="43.51" y="121.88" pressure="0.94"/>
    <point x="44.76" y="123.56" pressure="1.0"/>
    <point x="46.83" y="123.92" pressure="0.94"/>
    <point x="48.89" y="123.48" pressure="0.79"/>
  </stroke>
  <stroke id="254" atlas="0" sx="92" sy="302" w="10" h="17" x="249" y="90" layer="2" colour="#562C15" size="4.2">
    <point x="253.5" y="94.5" pressure="0.79"/>
    <point x="253.6" y="96.6" pressure="0.94"/>
    <point x="254.35" y="98.56" pressure="1.0"/>
    <point x="254.21" y="100.65" pressure="0.94"/>
    <point x="253.57" y="102.65" pressure="0.79"/>
  </stroke>
  <stroke id="255" atlas="0" sx="223" sy="302" w="13" h="16" x="113" y="16" layer="2" colour="#7E583D" size="4.2">
    <point x="118.5" y="27.5" pressure="0.79"/>
    <point x="117.87" y="25.5" pressure="0.94"/>
    <point x="118.78" y="23.6" pressure="1.0"/>
    <point x="119.84" y="21.79" pressure="0.94"/>
    <point x="121.33" y="20.32" pressure="0.79"/>
  </stroke>
  <stroke id="256" atlas="0" sx="598" sy="302" w="19" h="13" x="57" y="114" layer="2" colour="#9F6F4C" size="4.2">
    <point x="61.5" y="118.5" pressure="0.77"/>
    <point x="62.77" y="120.17" pressure="0.89"/>
    <point x="64.74" y="120.9" pressure="0.97"/>
    <point x="66.77" y="121.42" pressure="1.0"/>
    <point x="68.75" y="122.14" pressure="0.97"/>
    <point x="70.69" y="122.94" pressure="0.89"/>
    <point x="72.13" y="121.42" pressure="0.77"/>
  </stroke>
  <stroke id="257" atlas="0" sx="2022" sy="275" w="19" h="17" x="286" y="223" layer="2" colour="#6C5547" size="4.2">
    <point x="290.5" y="239.5" pressure="0.75"/>
    <point x="290.57" y="237.4" pressure="0.84"/>
    <point x="290.78" y="235.31" pressure="0.91"/>
    <point x="291.06" y="233.23" pressure="0.97"/>
    <point x="291.71" y="231.23" pressure="1.0"/>
    <point x="292.79" y="229.43" pressure="1.0"/>
    <point x="294.43" y="228.12" pressure="0.97"/>
    <point x="296.53" y="228.03" pressure="0.91"/>
    <point x="298.54" y="228.65" pressure="0.84"/>
    <point x="300.4" y="229.62" pressure="0.75"/>
  </stroke>
  <stroke id="258" atlas="0" sx="175" sy="275" w="28" h="25" x="250" y="33" layer="2" colour="#A36F58" size="4.2">
    <point x="273.5" y="37.5" pressure="0.73"/>
    <point x="272.68" y="39.43" pressure="0.78"/>
    <point x="271.36" y="41.07" pressure="0.83"/>
    <point x="270.06" y="42.71" pressure="0.88"/>
    <point x="268.87" y="44.45" pressure="0.92"/>
    <point x="268.07" y="46.39" pressure="0.96"/>
    <point x="267.02" y="48.21" pressure="0.98"/>
    <point x="266.02" y="50.06" pressure="0.99"/>
    <point x="264.98" y="51.88" pressure="1.0"/>
    <point x="263.61" y="53.46" pressure="0.99"/>
    <point x="261.51" y="53.58" pressure="0.98"/>
    <point x="260.7" y="51.64" pressure="0.96"/>
    <point x="260.34" y="49.57" pressure="0.92"/>
    <point x="258.99" y="47.97" pressure="0.88"/>
    <point x="257.1" y="47.04" pressure="0.83"/>
    <point x="255.28" y="46.0" pressure="0.78"/>
    <point x="254.47" y="44.06" pressure="0.73"/>
  </stroke>
  <stroke id="259" atlas="0" sx="1454" sy="275" w="26" h="19" x="41" y="215" layer="2" colour="#BD9D90" size="4.2">
    <point x="45.5" y="229.5" pressure="0.74"/>
    <point x="46.76" y="227.82" pressure="0.82"/>
    <point x="48.28" y="226.38" pressure="0.9"/>
    <point x="50.29" y="225.74" pressure="0.95"/>
    <point x="52.24" y="224.97" pressure="0.99"/>
    <point x="53.94" y="223.73" pressure="1.0"/>
    <point x="55.54" y="222.37" pressure="0.99"/>
    <point x="57.09" y="220.96" pressure="0.95"/>
    <point x="59.19" y="221.11" pressure="0.9"/>
    <point x="60.69" y="219.64" pressure="0.82"/>
    <point x="62.33" y="220.95" pressure="0.74"/>
  </stroke>
  <stroke id="260" atlas="0" sx="300" sy="302" w="27" h="15" x="246" y="182" layer="2" colour="#8A705C" size="4.2">
    <point x="268.5" y="188.5" pressure="0.74"/>
    <point x="267.42" y="190.3" pressure="0.82"/>
    <point x="265.49" y="191.14" pressure="0.9"/>
    <point x="263.48" y="191.73" pressure="0.95"/>
    <point x="261.39" y="191.95" pressure="0.99"/>
    <point x="259.3" y="191.72" pressure="1.0"/>
    <point x="257.42" y="190.8" pressure="0.99"/>
    <point x="255.69" y="189.6" pressure="0.95"/>
    <point x="253.91" y="188.49" pressure="0.9"/>
    <point x="252.03" y="187.54" pressure="0.82"/>
    <point x="250.07" y="186.79" pressure="0.74"/>
  </stroke>
  <stroke id="261" atlas="0" sx="966" sy="302" w="16" h="11" x="245" y="19" layer="2" colour="#AD8975" size="4.2">
    <point x="249.5" y="24.5" pressure="0.79"/>
    <point x="251.52" y="25.08" pressure="0.94"/>
    <point x="252.87" y="23.47" pressure="1.0"/>
    <point x="254.96" y="23.6" pressure="0.94"/>
    <point x="256.88" y="24.46" pressure="0.79"/>
  </stroke>
  <stroke id="262" atlas="0" sx="40" sy="302" w="14" h="17" x="95" y="164" layer="2" colour="#B0866A" size="4.2">
    <point x="100.5" y="168.5" pressure="0.77"/>
    <point x="101.51" y="170.34" pressure="0.89"/>
    <point x="99.68" y="171.38" pressure="0.97"/>
    <point x="99.26" y="173.43" pressure="1.0"/>
    <point x="101.15" y="174.36" pressure="0.97"/>
    <point x="102.99" y="175.37" pressure="0.89"/>
    <point x="104.69" y="176.6" pressure="0.77"/>
  </stroke>
  <stroke id="263" atlas="0" sx="569" sy="302" w="7" h="14" x="0" y="203" layer="2" colour="#6B3F21" size="4.2">
    <point x="0.5" y="207.5" pressure="0.81"/>
    <point x="2.12" y="208.84" pressure="0.98"/>
    <point x="2.7" y="210.85" pressure="0.98"/>
    <point x="1.32" y="212.43" pressure="0.81"/>
  </stroke>
  <stroke id="264" atlas="0" sx="1532" sy="275" w="24" h="19" x="184" y="188" layer="2" colour="#6D220E" size="4.2">
    <point x="188.5" y="202.5" pressure="0.73"/>
    <point x="190.11" y="201.15" pressure="0.78"/>
    <point x="191.69" y="199.76" pressure="0.83"/>
    <point x="192.95" y="198.08" pressure="0.88"/>
    <point x="194.25" y="196.44" pressure="0.92"/>
    <point x="196.31" y="196.03" pressure="0.96"/>
    <point x="198.28" y="196.75" pressure="0.98"/>
    <point x="200.29" y="196.11" pressure="0.99"/>
    <point x="202.36" y="196.43" pressure="1.0"/>
    <point x="203.82" y="194.91" pressure="0.99"/>
    <point x="203.11" y="192.93" pressure="0.98"/>
    <point x="201.02" y="193.15" pressure="0.96"/>
    <point x="198.96" y="193.55" pressure="0.92"/>
    <point x="197.42" y="194.98" pressure="0.88"/>
    <point x="195.41" y="195.57" pressure="0.83"/>
    <point x="193.31" y="195.58" pressure="0.78"/>
    <point x="191.35" y="196.34" pressure="0.73"/>
  </stroke>
  <stroke id="265" atlas="0" sx="208" sy="302" w="14" h="16" x="261" y="31" layer="2" colour="#9A5F42" size="4.2">
    <point x="270.5" y="35.5" pressure="0.78"/>
    <point x="270.96" y="37.55" pressure="0.91"/>
    <point x="269.64" y="39.18" pressure="0.99"/>
    <point x="267.76" y="40.12" pressure="0.99"/>
    <point x="265.91" y="41.11" pressure="0.91"/>
    <point x="266.7" y="43.05" pressure="0.78"/>
  </stroke>
  <stroke id="266" atlas="0" sx="55" sy="302" w="12" h="17" x="220" y="104" layer="2" colour="#40381C" size="4.2">
    <point x="227.5" y="116.5" pressure="0.79"/>
    <point x="226.45" y="114.68" pressure="0.94"/>
    <point x="225.41" y="112.86" pressure="1.0"/>
    <point x="224.77" y="110.86" pressure="0.94"/>
    <point x="224.18" y="108.84" pressure="0.79"/>
  </stroke>
  <stroke id="267" atlas="0" sx="2001" sy="275" w="20" h="17" x="4" y="172" layer="2" colour="#AF9085" size="4.2">
    <point x="19.5" y="182.5" pressure="0.74"/>
    <point x="17.42" y="182.8" pressure="0.82"/>
    <point x="15.37" y="183.24" pressure="0.9"/>
    <point x="13.59" y="184.37" pressure="0.95"/>
    <point x="12.09" y="182.9" pressure="0.99"/>
    <point x="10.37" y="184.11" pressure="1.0"/>
    <point x="8.52" y="183.12" pressure="0.99"/>
    <point x="8.84" y="181.04" pressure="0.95"/>
    <point x="10.65" y="179.98" pressure="0.9"/>
    <point x="11.21" y="177.95" pressure="0.82"/>
    <point x="9.99" y="176.25" pressure="0.74"/>
  </stroke>
  <stroke id="268" atlas="0" sx="211" sy="239" w="11" h="35" x="197" y="129" layer="2" colour="#C69667" size="4.2">
    <point x="202.5" y="159.5" pressure="0.73"/>
    <point x="201.71" y="157.55" pressure="0.8"/>
    <point x="201.98" y="155.47" pressure="0.86"/>
    <point x="202.72" y="153.51" pressure="0.91"/>
    <point x="203.1" y="151.44" pressure="0.95"/>
    <point x="202.21" y="149.54" pressure="0.98"/>
    <point x="202.46" y="147.45" pressure="1.0"/>
    <point x="202.94" y="145.41" pressure="1.0"/>
    <point x="203.37" y="143.35" pressure="0.98"/>
    <point x="203.95" y="141.34" pressure="0.95"/>
    <point x="203.43" y="139.3" pressure="0.91"/>
    <point x="202.47" y="137.43" pressure="0.86"/>
    <point x="201.57" y="135.54" pressure="0.8"/>
    <point x="201.04" y="133.51" pressure="0.73"/>
  </stroke>
  <stroke id="269" atlas="0" sx="526" sy="302" w="14" h="14" x="61" y="133" layer="2" colour="#7B4521" size="4.2">
    <point x="69.5" y="137.5" pressure="0.79"/>
    <point x="70.31" y="139.44" pressure="0.94"/>
    <point x="69.34" y="141.3" pressure="1.0"/>
    <point x="67.35" y="141.98" pressure="0.94"/>
    <point x="65.48" y="142.93" pressure="0.79"/>
  </stroke>
  <stroke id="270" atlas="0" sx="364" sy="302" w="13" h="15" x="51" y="76" layer="2" colour="#875128" size="4.2">
    <point x="56.5" y="80.5" pressure="0.79"/>
    <point x="56.76" y="82.58" pressure="0.94"/>
    <point x="55.58" y="84.32" pressure="1.0"/>
    <point x="57.19" y="85.67" pressure="0.94"/>
    <point x="59.17" y="86.35" pressure="0.79"/>
  </stroke>
  <stroke id="271" atlas="0" sx="1578" sy="275" w="12" h="19" x="221" y="100" layer="2" colour="#181709" size="4.2">
    <point x="228.5" y="114.5" pressure="0.78"/>
    <point x="227.42" y="112.7" pressure="0.91"/>
    <point x="226.81" y="110.69" pressure="0.99"/>
    <point x="226.48" y="108.62" pressure="0.99"/>
    <point x="226.0" y="106.57" pressure="0.91"/>
    <point x="225.73" y="104.49" pressure="0.78"/>
  </stroke>
  <stroke id="272" atlas="0" sx="1604" sy="302" w="9" h="5" x="91" y="0" layer="2" colour="#9A7256" size="4.2">
    <point x="95.5" y="0.5" pressure="1.0"/>
  </stroke>
  <stroke id="273" atlas="0" sx="251" sy="302" w="12" h="16" x="253" y="55" layer="2" colour="#A58164" size="4.2">
    <point x="257.5" y="59.5" pressure="0.79"/>
    <point x="258.23" y="61.47" pressure="0.94"/>
    <point x="258.04" y="63.56" pressure="1.0"/>
    <point x="258.98" y="65.44" pressure="0.94"/>
    <point x="260.4" y="66.99" pressure="0.79"/>
  </stroke>
  <stroke id="274" atlas="0" sx="1044" sy="275" w="38" h="21" x="95" y="108" layer="2" colour="#BE906A" size="4.2">
    <point x="128.5" y="124.5" pressure="0.73"/>
    <point x="126.48" y="123.93" pressure="0.78"/>
    <point x="124.42" y="123.5" pressure="0.83"/>
    <point x="122.34" y="123.72" pressure="0.88"/>
    <point x="120.25" y="123.46" pressure="0.92"/>
    <point x="118.18" y="123.14" pressure="0.96"/>
    <point x="116.08" y="123.16" pressure="0.98"/>
    <point x="113.98" y="123.07" pressure="0.99"/>
    <point x="112.14" y="122.04" pressure="1.0"/>
    <point x="110.49" y="120.75" pressure="0.99"/>
    <point x="108.53" y="119.99" pressure="0.98"/>
    <point x="107.05" y="118.5" pressure="0.96"/>
    <point x="105.01" y="118.01" pressure="0.92"/>
    <point x="103.76" y="116.32" pressure="0.88"/>
    <point x="102.79" y="114.46" pressure="0.83"/>
    <point x="101.14" y="113.16" pressure="0.78"/>
    <point x="99.31" y="112.13" pressure="0.73"/>
  </stroke>
  <stroke id="275" atlas="0" sx="618" sy="302" w="14" h="13" x="142" y="153" layer="2" colour="#925525" size="4.2">
    <point x="151.5" y="157.5" pressure="0.79"/>
    <point x="150.51" y="159.35" pressure="0.94"/>
    <point x="149.13" y="160.93" pressure="1.0"/>
    <point x="147.18" y="160.17" pressure="0.94"/>
    <point x="145.99" y="158.43" pressure="0.79"/>
  </stroke>
  <stroke id="276" atlas="0" sx="79" sy="275" w="16" h="26" x="158" y="92" layer="2" colour="#BB8F69" size="4.2">
    <point x="169.5" y="113.5" pressure="0.75"/>
    <point x="168.82" y="111.51" pressure="0.84"/>
    <point x="168.38" y="109.46" pressure="0.91"/>
    <point x="168.58" y="107.37" pressure="0.97"/>
    <point x="168.0" y="105.35" pressure="1.0"/>
    <point x="167.08" y="103.46" pressure="1.0"/>
    <point x="166.69" y="101.4" pressure="0.97"/>
    <point x="165.53" y="99.65" pressure="0.91"/>
    <point x="164.32" y="97.93" pressure="0.84"/>
    <point x="162.55" y="96.81" pressure="0.75"/>
  </stroke>
  <stroke id="277" atlas="0" sx="1614" sy="302" w="9" h="5" x="57" y="235" layer="2" colour="#B8988C" size="4.2">
    <point x="61.5" y="239.5" pressure="1.0"/>
  </stroke>
  <stroke id="278" atlas="0" sx="1315" sy="275" w="12" h="20" x="0" y="158" layer="2" colour="#A38378" size="4.2">
    <point x="0.5" y="162.5" pressure="0.73"/>
    <point x="2.41" y="163.38" pressure="0.8"/>
    <point x="3.59" y="165.12" pressure="0.86"/>
    <point x="4.97" y="166.7" pressure="0.91"/>
    <point x="6.59" y="168.04" pressure="0.95"/>
    <point x="7.7" y="169.82" pressure="0.98"/>
    <point x="7.24" y="171.87" pressure="1.0"/>
    <point x="5.56" y="173.13" pressure="1.0"/>
    <point x="4.21" y="171.52" pressure="0.98"/>
    <point x="5.3" y="169.72" pressure="0.95"/>
    <point x="5.5" y="167.63" pressure="0.91"/>
    <point x="4.0" y="166.17" pressure="0.86"/>
    <point x="2.38" y="164.83" pressure="0.8"/>
    <point x="1.07" y="163.19" pressure="0.73"/>
  </stroke>
  <stroke id="279" atlas="0" sx="1624" sy="302" w="9" h="5" x="20" y="235" layer="2" colour="#B29180" size="4.2">
    <point x="24.5" y="239.5" pressure="1.0"/>
  </stroke>
  <stroke id="280" atlas="0" sx="633" sy="302" w="14" h="13" x="38" y="29" layer="2" colour="#8A6249" size="4.2">
    <point x="46.5" y="33.5" pressure="0.79"/>
    <point x="47.06" y="35.52" pressure="0.94"/>
    <point x="46.74" y="37.6" pressure="1.0"/>
    <point x="44.64" y="37.76" pressure="0.94"/>
    <point x="42.59" y="37.29" pressure="0.79"/>
  </stroke>
  <stroke id="281" atlas="0" sx="257" sy="275" w="22" h="25" x="72" y="85" layer="2" colour="#B98E6C" size="4.2">
    <point x="76.5" y="89.5" pressure="0.74"/>
    <point x="77.61" y="91.28" pressure="0.82"/>
    <point x="78.59" y="93.14" pressure="0.9"/>
    <point x="79.95" y="94.74" pressure="0.95"/>
    <point x="81.45" y="96.21" pressure="0.99"/>
    <point x="82.44" y="98.06" pressure="1.0"/>
    <point x="83.81" y="99.65" pressure="0.99"/>
    <point x="85.43" y="100.99" pressure="0.95"/>
    <point x="87.03" y="102.35" pressure="0.9"/>
    <point x="87.82" y="104.3" pressure="0.82"/>
    <point x="89.51" y="105.54" pressure="0.74"/>
  </stroke>
  <stroke id="282" atlas="0" sx="641" sy="275" w="28" h="23" x="121" y="217" layer="2" colour="#987564" size="4.2">
    <point x="144.5" y="239.5" pressure="0.73"/>
    <point x="142.42" y="239.18" pressure="0.79"/>
    <point x="140.34" y="239.42" pressure="0.85"/>
    <point x="139.46" y="237.51" pressure="0.9"/>
    <point x="137.62" y="236.5" pressure="0.94"/>
    <point x="136.05" y="235.11" pressure="0.97"/>
    <point x="134.87" y="233.37" pressure="0.99"/>
    <point x="133.55" y="231.74" pressure="1.0"/>
    <point x="132.94" y="229.73" pressure="0.99"/>
    <point x="131.92" y="227.9" pressure="0.97"/>
    <point x="130.25" y="226.62" pressure="0.94"/>
    <point x="128.26" y="225.95" pressure="0.9"/>
    <point x="126.31" y="225.17" pressure="0.85"/>
    <point x="125.92" y="223.1" pressure="0.79"/>
    <point x="125.0" y="221.21" pressure="0.73"/>
  </stroke>
  <stroke id="283" atlas="0" sx="508" sy="302" w="17" h="14" x="82" y="64" layer="2" colour="#834F2E" size="4.2">
    <point x="86.5" y="73.5" pressure="0.78"/>
    <point x="87.15" y="71.5" pressure="0.91"/>
    <point x="89.04" y="70.58" pressure="0.99"/>
    <point x="91.05" y="69.97" pressure="0.99"/>
    <point x="93.06" y="69.37" pressure="0.91"/>
    <point x="95.07" y="68.77" pressure="0.78"/>
  </stroke>
  <stroke id="284" atlas="0" sx="1738" sy="275" w="14" h="18" x="242" y="12" layer="2" colour="#AD896F" size="4.2">
    <point x="246.5" y="25.5" pressure="0.77"/>
    <point x="248.45" y="24.72" pressure="0.89"/>
    <point x="250.51" y="24.32" pressure="0.97"/>
    <point x="251.87" y="22.72" pressure="1.0"/>
    <point x="251.0" y="20.81" pressure="0.97"/>
    <point x="251.23" y="18.72" pressure="0.89"/>
    <point x="250.62" y="16.72" pressure="0.77"/>
  </stroke>
  <stroke id="285" atlas="0" sx="289" sy="302" w="10" h="16" x="260" y="24" layer="2" colour="#9E634B" size="4.2">
    <point x="265.5" y="35.5" pressure="0.79"/>
    <point x="264.04" y="33.99" pressure="0.94"/>
    <point x="264.6" y="31.97" pressure="1.0"/>
    <point x="265.54" y="30.09" pressure="0.94"/>
    <point x="266.07" y="28.06" pressure="0.79"/>
  </stroke>
  <stroke id="286" atlas="0" sx="378" sy="302" w="13" h="15" x="200" y="212" layer="2" colour="#815C44" size="4.2">
    <point x="205.5" y="222.5" pressure="0.79"/>
    <point x="204.94" y="220.48" pressure="0.94"/>
    <point x="206.61" y="219.21" pressure="1.0"/>
    <point x="208.56" y="218.43" pressure="0.94"/>
    <point x="208.02" y="216.4" pressure="0.79"/>
  </stroke>
  <stroke id="287" atlas="0" sx="112" sy="275" w="15" h="26" x="151" y="91" layer="2" colour="#B28C77" size="4.2">
    <point x="161.5" y="97.5" pressure="0.74"/>
    <point x="159.78" y="96.29" pressure="0.81"/>
    <point x="157.86" y="95.45" pressure="0.88"/>
    <point x="155.95" y="96.33" pressure="0.94"/>
    <point x="156.14" y="98.42" pressure="0.98"/>
    <point x="156.18" y="100.52" pressure="1.0"/>
    <point x="155.52" y="102.51" pressure="1.0"/>
    <point x="155.68" y="104.61" pressure="0.98"/>
    <point x="156.19" y="106.64" pressure="0.94"/>
    <point x="156.05" y="108.74" pressure="0.88"/>
    <point x="156.26" y="110.83" pressure="0.81"/>
    <point x="156.57" y="112.9" pressure="0.74"/>
  </stroke>
  <stroke id="288" atlas="0" sx="558" sy="275" w="16" h="24" x="138" y="100" layer="2" colour="#2C140D" size="4.2">
    <point x="143.5" y="110.5" pressure="0.73"/>
    <point x="144.77" y="108.83" pressure="0.8"/>
    <point x="145.64" y="106.92" pressure="0.86"/>
    <point x="146.63" y="105.06" pressure="0.91"/>
    <point x="148.68" y="105.5" pressure="0.95"/>
    <point x="149.06" y="107.57" pressure="0.98"/>
    <point x="149.22" y="109.66" pressure="1.0"/>
    <point x="149.21" y="111.76" pressure="1.0"/>
    <point x="149.05" y="113.85" pressure="0.98"/>
    <point x="148.91" y="115.95" pressure="0.95"/>
    <point x="148.02" y="117.85" pressure="0.91"/>
    <point x="146.49" y="119.28" pressure="0.86"/>
    <point x="144.46" y="119.84" pressure="0.8"/>
    <point x="142.38" y="120.14" pressure="0.73"/>
  </stroke>
  <stroke id="289" atlas="0" sx="1516" sy="302" w="16" h="7" x="205" y="0" layer="2" colour="#936943" size="4.2">
    <point x="216.5" y="0.5" pressure="0.79"/>
    <point x="215.27" y="2.2" pressure="0.94"/>
    <point x="213.19" y="2.49" pressure="1.0"/>
    <point x="211.56" y="1.17" pressure="0.94"/>
    <point x="209.47" y="0.94" pressure="0.79"/>
  </stroke>
  <stroke id="290" atlas="0" sx="1308" sy="302" w="11" h="9" x="215" y="0" layer="2" colour="#9D734C" size="4.2">
    <point x="221.5" y="4.5" pressure="0.85"/>
    <point x="219.91" y="3.12" pressure="1.0"/>
    <point x="220.59" y="1.13" pressure="0.85"/>
  </stroke>
  <stroke id="291" atlas="0" sx="406" sy="302" w="12" h="15" x="261" y="25" layer="2" colour="#9B5E43" size="4.2">
    <point x="268.5" y="35.5" pressure="0.79"/>
    <point x="268.83" y="33.43" pressure="0.94"/>
    <point x="267.78" y="31.61" pressure="1.0"/>
    <point x="267.03" y="29.64" pressure="0.94"/>
    <point x="264.93" y="29.55" pressure="0.79"/>
  </stroke>
  <stroke id="292" atlas="0" sx="1232" sy="302" w="15" h="9" x="122" y="231" layer="2" colour="#9F7A68" size="4.2">
    <point x="132.5" y="238.5" pressure="0.79"/>
    <point x="131.19" y="236.86" pressure="0.94"/>
    <point x="129.5" y="235.62" pressure="1.0"/>
    <point x="127.89" y="236.98" pressure="0.94"/>
    <point x="126.44" y="238.49" pressure="0.79"/>
  </stroke>
  <stroke id="293" atlas="0" sx="1881" sy="275" w="24" h="17" x="130" y="189" layer="2" colour="#9F693A" size="4.2">
    <point x="134.5" y="194.5" pressure="0.75"/>
    <point x="136.59" y="194.29" pressure="0.84"/>
    <point x="138.66" y="193.92" pressure="0.91"/>
    <point x="140.63" y="194.64" pressure="0.97"/>
    <point x="142.42" y="195.74" pressure="1.0"/>
    <point x="144.15" y="196.92" pressure="1.0"/>
    <point x="146.09" y="197.75" pressure="0.97"/>
    <point x="148.11" y="198.32" pressure="0.91"/>
    <point x="149.96" y="199.31" pressure="0.84"/>
    <point x="149.71" y="201.4" pressure="0.75"/>
  </stroke>
  <stroke id="294" atlas="0" sx="0" sy="302" w="19" h="17" x="30" y="223" layer="2" colour="#BF9F92" size="4.2">
    <point x="44.5" y="227.5" pressure="0.76"/>
    <point x="42.4" y="227.36" pressure="0.87"/>
    <point x="40.44" y="228.11" pressure="0.95"/>
    <point x="38.37" y="228.47" pressure="0.99"/>
    <point x="37.37" y="230.31" pressure="0.99"/>
    <point x="36.09" y="231.98" pressure="0.95"/>
    <point x="34.47" y="233.31" pressure="0.87"/>
    <point x="34.87" y="235.37" pressure="0.76"/>
  </stroke>
  <stroke id="295" atlas="0" sx="1088" sy="302" w="17" h="10" x="116" y="124" layer="2" colour="#B38451" size="4.2">
    <point x="120.5" y="128.5" pressure="0.79"/>
    <point x="122.5" y="129.14" pressure="0.94"/>
    <point x="124.58" y="129.46" pressure="1.0"/>
    <point x="126.67" y="129.59" pressure="0.94"/>
    <point x="128.76" y="129.82" pressure="0.79"/>
  </stroke>
  <stroke id="296" atlas="0" sx="1354" sy="302" w="5" h="9" x="315" y="223" layer="2" colour="#95827C" size="4.2">
    <point x="319.5" y="227.5" pressure="1.0"/>
  </stroke>
  <stroke id="297" atlas="0" sx="1634" sy="302" w="9" h="5" x="65" y="235" layer="2" colour="#B19081" size="4.2">
    <point x="69.5" y="239.5" pressure="1.0"/>
  </stroke>
  <stroke id="298" atlas="0" sx="1557" sy="275" w="20" h="19" x="31" y="167" layer="2" colour="#996D53" size="4.2">
    <point x="41.5" y="178.5" pressure="0.73"/>
    <point x="43.6" y="178.47" pressure="0.79"/>
    <point x="45.7" y="178.5" pressure="0.84"/>
    <point x="46.23" y="180.53" pressure="0.89"/>
    <point x="44.33" y="181.44" pressure="0.93"/>
    <point x="42.26" y="181.74" pressure="0.96"/>
    <point x="40.16" y="181.72" pressure="0.99"/>
    <point x="38.08" y="181.41" pressure="1.0"/>
    <point x="36.06" y="180.83" pressure="1.0"/>
    <point x="35.17" y="178.92" pressure="0.99"/>
    <point x="35.88" y="176.95" pressure="0.96"/>
    <point x="36.15" y="174.86" pressure="0.93"/>
    <point x="38.07" y="174.01" pressure="0.89"/>
    <point x="40.06" y="173.33" pressure="0.84"/>
    <point x="42.08" y="172.76" pressure="0.79"/>
    <point x="43.76" y="171.5" pressure="0.73"/>
  </stroke>
  <stroke id="299" atlas="0" sx="983" sy="302" w="16" h="11" x="34" y="172" layer="2" colour="#997056" size="4.2">
    <point x="38.5" y="177.5" pressure="0.79"/>
    <point x="40.55" y="177.03" pressure="0.94"/>
    <point x="42.64" y="177.26" pressure="1.0"/>
    <point x="44.68" y="176.79" pressure="0.94"/>
    <point x="45.91" y="178.49" pressure="0.79"/>
  </stroke>
  <stroke id="300" atlas="0" sx="757" sy="302" w="15" h="12" x="305" y="136" layer="2" colour="#6F5442" size="4.2">
    <point x="319.5" y="140.5" pressure="0.78"/>
    <point x="317.4" y="140.63" pressure="0.91"/>
    <point x="315.37" y="141.16" pressure="0.99"/>
    <point x="313.54" y="142.18" pressure="0.99"/>
    <point x="311.65" y="143.11" pressure="0.91"/>
    <point x="309.59" y="143.48" pressure="0.78"/>
  </stroke>
  <stroke id="301" atlas="0" sx="1703" sy="275" w="17" h="18" x="298" y="79" layer="2" colour="#5B4741" size="4.2">
    <point x="302.5" y="92.5" pressure="0.77"/>
    <point x="303.25" y="90.54" pressure="0.89"/>
    <point x="304.29" y="88.71" pressure="0.97"/>
    <point x="305.4" y="86.93" pressure="1.0"/>
    <point x="306.65" y="85.25" pressure="0.97"/>
    <point x="308.52" y="84.29" pressure="0.89"/>
    <point x="310.33" y="83.23" pressure="0.77"/>
  </stroke>
  <stroke id="302" atlas="0" sx="899" sy="275" w="15" h="23" x="149" y="80" layer="2" colour="#B18974" size="4.2">
    <point x="159.5" y="92.5" pressure="0.74"/>
    <point x="159.02" y="90.46" pressure="0.81"/>
    <point x="159.43" y="88.4" pressure="0.87"/>
    <point x="159.51" y="86.3" pressure="0.92"/>
    <point x="158.19" y="84.66" pressure="0.97"/>
    <point x="156.3" y="85.59" pressure="0.99"/>
    <point x="155.07" y="87.28" pressure="1.0"/>
    <point x="154.87" y="89.38" pressure="0.99"/>
    <point x="155.65" y="91.32" pressure="0.97"/>
    <point x="155.49" y="93.42" pressure="0.92"/>
    <point x="153.98" y="94.88" pressure="0.87"/>
    <point x="153.65" y="96.95" pressure="0.81"/>
    <point x="154.05" y="99.01" pressure="0.74"/>
  </stroke>
  <stroke id="303" atlas="0" sx="1366" sy="302" w="21" h="8" x="244" y="0" layer="2" colour="#AC8980" size="4.2">
    <point x="248.5" y="0.5" pressure="0.77"/>
    <point x="250.27" y="1.62" pressure="0.89"/>
    <point x="252.37" y="1.53" pressure="0.97"/>
    <point x="254.31" y="2.34" pressure="1.0"/>
    <point x="256.37" y="2.76" pressure="0.97"/>
    <point x="258.46" y="2.86" pressure="0.89"/>
    <point x="260.52" y="3.28" pressure="0.77"/>
  </stroke>
  <stroke id="304" atlas="0" sx="521" sy="275" w="18" h="24" x="23" y="105" layer="2" colour="#B68D72" size="4.2">
    <point x="36.5" y="109.5" pressure="0.75"/>
    <point x="34.84" y="110.79" pressure="0.84"/>
    <point x="33.09" y="111.94" pressure="0.91"/>
    <point x="31.68" y="113.5" pressure="0.97"/>
    <point x="30.14" y="114.93" pressure="1.0"/>
    <point x="28.86" y="116.59" pressure="1.0"/>
    <point x="29.15" y="118.67" pressure="0.97"/>
    <point x="28.19" y="120.54" pressure="0.91"/>
    <point x="27.64" y="122.56" pressure="0.84"/>
    <point x="28.63" y="124.42" pressure="0.75"/>
  </stroke>
  <stroke id="305" atlas="0" sx="392" sy="302" w="13" h="15" x="151" y="94" layer="2" colour="#B8927F" size="4.2">
    <point x="159.5" y="99.5" pressure="0.79"/>
    <point x="157.53" y="98.77" pressure="0.94"/>
    <point x="156.6" y="100.65" pressure="1.0"/>
    <point x="155.94" y="102.64" pressure="0.94"/>
    <point x="156.1" y="104.73" pressure="0.79"/>
  </stroke>
  <stroke id="306" atlas="0" sx="20" sy="302" w="19" h="17" x="234" y="152" layer="2" colour="#855B39" size="4.2">
    <point x="238.5" y="164.5" pressure="0.75"/>
    <point x="239.1" y="162.49" pressure="0.85"/>
    <point x="239.79" y="160.5" pressure="0.93"/>
    <point x="240.12" y="158.43" pressure="0.98"/>
    <point x="241.88" y="157.28" pressure="1.0"/>
    <point x="243.94" y="156.91" pressure="0.98"/>
    <point x="246.04" y="157.07" pressure="0.93"/>
    <point x="247.23" y="158.8" pressure="0.85"/>
    <point x="248.97" y="157.63" pressure="0.75"/>
  </stroke>
  <stroke id="307" atlas="0" sx="1721" sy="275" w="16" h="18" x="97" y="46" layer="2" colour="#986D4D" size="4.2">
    <point x="108.5" y="50.5" pressure="0.75"/>
    <point x="106.91" y="51.87" pressure="0.84"/>
    <point x="107.55" y="53.87" pressure="0.91"/>
    <point x="108.4" y="55.79" pressure="0.97"/>
    <point x="106.77" y="57.11" pressure="1.0"/>
    <point x="105.28" y="58.59" pressure="1.0"/>
    <point x="103.29" y="59.25" pressure="0.97"/>
    <point x="102.27" y="57.42" pressure="0.91"/>
    <point x="102.16" y="55.32" pressure="0.84"/>
    <point x="101.05" y="53.53" pressure="0.75"/>
  </stroke>
  <stroke id="308" atlas="0" sx="1978" sy="275" w="22" h="17" x="80" y="116" layer="2" colour="#996C48" size="4.2">
    <point x="96.5" y="128.5" pressure="0.75"/>
    <point x="97.57" y="126.69" pressure="0.85"/>
    <point x="96.18" y="125.12" pressure="0.93"/>
    <point x="94.22" y="124.37" pressure="0.98"/>
    <point x="92.29" y="123.53" pressure="1.0"/>
    <point x="90.37" y="122.69" pressure="0.98"/>
    <point x="88.38" y="122.02" pressure="0.93"/>
    <point x="86.6" y="120.91" pressure="0.85"/>
    <point x="84.57" y="121.45" pressure="0.75"/>
  </stroke>
  <stroke id="309" atlas="0" sx="956" sy="275" w="23" h="22" x="120" y="115" layer="2" colour="#965C2E" size="4.2">
    <point x="137.5" y="132.5" pressure="0.73"/>
    <point x="136.55" y="130.63" pressure="0.8"/>
    <point x="136.15" y="128.56" pressure="0.86"/>
    <point x="136.61" y="126.51" pressure="0.91"/>
    <point x="137.75" y="124.75" pressure="0.95"/>
    <point x="138.48" y="122.78" pressure="0.98"/>
    <point x="138.2" y="120.7" pressure="1.0"/>
    <point x="136.58" y="119.37" pressure="1.0"/>
    <point x="134.49" y="119.13" pressure="0.98"/>
    <point x="132.42" y="119.47" pressure="0.95"/>
    <point x="130.34" y="119.77" pressure="0.91"/>
    <point x="128.25" y="119.97" pressure="0.86"/>
    <point x="126.15" y="119.94" pressure="0.8"/>
    <point x="124.05" y="119.92" pressure="0.73"/>
  </stroke>
  <stroke id="310" atlas="0" sx="1000" sy="302" w="16" h="11" x="122" y="193" layer="2" colour="#92592B" size="4.2">
    <point x="133.5" y="197.5" pressure="0.79"/>
    <point x="131.85" y="198.8" pressure="0.94"/>
    <point x="129.79" y="199.21" pressure="1.0"/>
    <point x="127.99" y="198.13" pressure="0.94"/>
    <point x="125.89" y="198.08" pressure="0.79"/>
  </stroke>
  <stroke id="311" atlas="0" sx="264" sy="302" w="12" h="16" x="91" y="119" layer="2" colour="#8F633E" size="4.2">
    <point x="97.5" y="130.5" pressure="0.79"/>
    <point x="98.7" y="128.78" pressure="0.94"/>
    <point x="98.26" y="126.73" pressure="1.0"/>
    <point x="97.08" y="124.99" pressure="0.94"/>
    <point x="95.37" y="123.78" pressure="0.79"/>
  </stroke>
  <stroke id="312" atlas="0" sx="347" sy="302" w="16" h="15" x="56" y="134" layer="2" colour="#723C19" size="4.2">
    <point x="67.5" y="138.5" pressure="0.78"/>
    <point x="66.62" y="140.41" pressure="0.91"/>
    <point x="64.55" y="140.73" pressure="0.99"/>
    <point x="62.45" y="140.88" pressure="0.99"/>
    <point x="62.49" y="142.98" pressure="0.91"/>
    <point x="60.79" y="144.21" pressure="0.78"/>
  </stroke>
  <stroke id="313" atlas="0" sx="742" sy="275" w="23" h="23" x="274" y="163" layer="2" colour="#BDAAA7" size="4.2">
    <point x="283.5" y="179.5" pressure="0.73"/>
    <point x="285.33" y="180.53" pressure="0.79"/>
    <point x="287.34" y="181.13" pressure="0.84"/>
    <point x="289.43" y="180.9" pressure="0.89"/>
    <point x="291.09" y="179.61" pressure="0.93"/>
    <point x="291.56" y="177.56" pressure="0.96"/>
    <point x="292.22" y="175.57" pressure="0.99"/>
    <point x="292.64" y="173.51" pressure="1.0"/>
    <point x="291.52" y="171.74" pressure="1.0"/>
    <point x="290.11" y="170.18" pressure="0.99"/>
    <point x="288.68" y="168.64" pressure="0.96"/>
    <point x="286.89" y="167.54" pressure="0.93"/>
    <point x="284.81" y="167.23" pressure="0.89"/>
    <point x="282.72" y="167.4" pressure="0.84"/>
    <point x="280.67" y="167.87" pressure="0.79"/>
    <point x="278.65" y="168.41" pressure="0.73"/>
  </stroke>
  <stroke id="314" atlas="0" sx="328" sy="302" w="18" h="15" x="138" y="152" layer="2" colour="#955926" size="4.2">
    <point x="151.5" y="159.5" pressure="0.76"/>
    <point x="150.66" y="161.42" pressure="0.87"/>
    <point x="148.86" y="162.51" pressure="0.95"/>
    <point x="146.83" y="161.98" pressure="0.99"/>
    <point x="146.6" y="159.89" pressure="0.99"/>
    <point x="144.52" y="159.6" pressure="0.95"/>
    <point x="143.26" y="157.92" pressure="0.87"/>
    <point x="142.36" y="156.03" pressure="0.76"/>
  </stroke>
  <stroke id="315" atlas="0" sx="874" sy="302" w="18" h="11" x="25" y="116" layer="2" colour="#B8937C" size="4.2">
    <point x="38.5" y="120.5" pressure="0.78"/>
    <point x="36.71" y="121.6" pressure="0.91"/>
    <point x="34.74" y="120.88" pressure="0.99"/>
    <point x="32.7" y="120.37" pressure="0.99"/>
    <point x="30.83" y="121.32" pressure="0.91"/>
    <point x="29.67" y="123.08" pressure="0.78"/>
  </stroke>
  <stroke id="316" atlas="0" sx="1644" sy="302" w="9" h="5" x="302" y="235" layer="2" colour="#8C7570" size="4.2">
    <point x="306.5" y="239.5" pressure="1.0"/>
  </stroke>
  <stroke id="317" atlas="0" sx="541" sy="302" w="13" h="14" x="185" y="130" layer="2" colour="#B77E46" size="4.2">
    <point x="193.5" y="134.5" pressure="0.79"/>
    <point x="191.99" y="135.96" pressure="0.94"/>
    <point x="193.11" y="137.73" pressure="1.0"/>
    <point x="191.64" y="139.23" pressure="0.94"/>
    <point x="189.71" y="140.04" pressure="0.79"/>
  </stroke>
  <stroke id="318" atlas="0" sx="1591" sy="275" w="11" h="19" x="182" y="47" layer="2" colour="#9E7A5A" size="4.2">
    <point x="186.5" y="61.5" pressure="0.78"/>
    <point x="187.9" y="59.93" pressure="0.91"/>
    <point x="188.24" y="57.86" pressure="0.99"/>
    <point x="188.12" y="55.76" pressure="0.99"/>
    <point x="187.91" y="53.68" pressure="0.91"/>
    <point x="187.52" y="51.61" pressure="0.78"/>
  </stroke>
  <stroke id="319" atlas="0" sx="1705" sy="195" w="17" h="37" x="244" y="92" layer="2" colour="#6C3E1F" size="4.2">
    <point x="255.5" y="96.5" pressure="0.73"/>
    <point x="256.12" y="98.51" pressure="0.79"/>
    <point x="255.97" y="100.6" pressure="0.85"/>
    <point x="255.37" y="102.61" pressure="0.9"/>
    <point x="254.9" y="104.66" pressure="0.94"/>
    <point x="254.53" y="106.73" pressure="0.97"/>
    <point x="254.18" y="108.8" pressure="0.99"/>
    <point x="253.67" y="110.84" pressure="1.0"/>
    <point x="253.23" y="112.89" pressure="0.99"/>
    <point x="252.76" y="114.94" pressure="0.97"/>
    <point x="252.3" y="116.98" pressure="0.94"/>
    <point x="251.53" y="118.94" pressure="0.9"/>
    <point x="250.54" y="120.79" pressure="0.85"/>
    <point x="249.55" y="122.64" pressure="0.79"/>
    <point x="248.54" y="124.48" pressure="0.73"/>
  </stroke>
  <stroke id="320" atlas="0" sx="172" sy="302" w="19" h="16" x="66" y="75" layer="2" colour="#C19570" size="4.2">
    <point x="80.5" y="86.5" pressure="0.76"/>
    <point x="80.21" y="84.42" pressure="0.87"/>
    <point x="79.68" y="82.39" pressure="0.95"/>
    <point x="78.84" y="80.46" pressure="0.99"/>
    <point x="76.8" y="79.97" pressure="0.99"/>
    <point x="74.7" y="79.92" pressure="0.95"/>
    <point x="72.9" y="80.99" pressure="0.87"/>
    <point x="70.8" y="80.99" pressure="0.76"/>
  </stroke>
  <stroke id="321" atlas="0" sx="773" sy="302" w="15" h="12" x="27" y="186" layer="2" colour="#B49487" size="4.2">
    <point x="31.5" y="193.5" pressure="0.79"/>
    <point x="32.88" y="191.91" pressure="0.94"/>
    <point x="34.21" y="190.29" pressure="1.0"/>
    <point x="35.94" y="191.48" pressure="0.94"/>
    <point x="37.32" y="189.91" pressure="0.79"/>
  </stroke>
  <stroke id="322" atlas="0" sx="231" sy="275" w="25" h="25" x="212" y="195" layer="2" colour="#997455" size="4.2">
    <point x="216.5" y="202.5" pressure="0.73"/>
    <point x="218.01" y="201.04" pressure="0.78"/>
    <point x="219.95" y="200.23" pressure="0.83"/>
    <point x="221.99" y="199.72" pressure="0.88"/>
    <point x="222.53" y="201.75" pressure="0.92"/>
    <point x="224.63" y="201.69" pressure="0.96"/>
    <point x="226.72" y="201.82" pressure="0.98"/>
    <point x="228.78" y="202.25" pressure="0.99"/>
    <point x="230.81" y="202.78" pressure="1.0"/>
    <point x="232.36" y="204.19" pressure="0.99"/>
    <point x="231.98" y="206.26" pressure="0.98"/>
    <point x="229.98" y="206.92" pressure="0.96"/>
    <point x="228.15" y="207.94" pressure="0.92"/>
    <point x="227.48" y="209.93" pressure="0.88"/>
    <point x="227.86" y="212.0" pressure="0.83"/>
    <point x="228.46" y="214.01" pressure="0.78"/>
    <point x="228.47" y="216.11" pressure="0.73"/>
  </stroke>
  <stroke id="323" atlas="0" sx="419" sy="302" w="6" h="15" x="314" y="205" layer="2" colour="#BDA6A0" size="4.2">
    <point x="319.5" y="209.5" pressure="0.81"/>
    <point x="318.35" y="211.26" pressure="0.98"/>
    <point x="318.84" y="213.3" pressure="0.98"/>
    <point x="319.89" y="215.13" pressure="0.81"/>
  </stroke>
  <stroke id="324" atlas="0" sx="1893" sy="239" w="33" h="27" x="106" y="49" layer="2" colour="#9C7557" size="4.2">
    <point x="110.5" y="53.5" pressure="0.73"/>
    <point x="111.97" y="55.0" pressure="0.78"/>
    <point x="112.89" y="56.89" pressure="0.83"/>
    <point x="112.64" y="58.97" pressure="0.88"/>
    <point x="114.62" y="59.67" pressure="0.92"/>
    <point x="116.48" y="58.7" pressure="0.96"/>
    <point x="118.44" y="59.45" pressure="0.98"/>
    <point x="119.83" y="61.02" pressure="0.99"/>
    <point x="121.12" y="62.68" pressure="1.0"/>
    <point x="122.8" y="63.94" pressure="0.99"/>
    <point x="124.7" y="64.83" pressure="0.98"/>
    <point x="126.47" y="65.97" pressure="0.96"/>
    <point x="127.32" y="67.89" pressure="0.92"/>
    <point x="129.3" y="68.57" pressure="0.88"/>
    <point x="131.24" y="69.37" pressure="0.83"/>
    <point x="133.09" y="70.37" pressure="0.78"/>
    <point x="134.83" y="71.54" pressure="0.73"/>
  </stroke>
  <stroke id="325" atlas="0" sx="931" sy="302" w="17" h="11" x="134" y="1" layer="2" colour="#825E42" size="4.2">
    <point x="138.5" y="6.5" pressure="0.79"/>
    <point x="140.48" y="5.81" pressure="0.94"/>
    <point x="142.44" y="6.55" pressure="1.0"/>
    <point x="144.15" y="7.79" pressure="0.94"/>
    <point x="146.22" y="7.45" pressure="0.79"/>
  </stroke>
  <stroke id="326" atlas="0" sx="735" sy="302" w="21" h="12" x="273" y="110" layer="2" colour="#C4ABA6" size="4.2">
    <point x="277.5" y="114.5" pressure="0.77"/>
    <point x="279.02" y="115.94" pressure="0.89"/>
    <point x="281.06" y="116.46" pressure="0.97"/>
    <point x="283.11" y="116.93" pressure="1.0"/>
    <point x="285.14" y="117.46" pressure="0.97"/>
    <point x="287.21" y="117.82" pressure="0.89"/>
    <point x="289.29" y="118.06" pressure="0.77"/>
  </stroke>
  <stroke id="327" atlas="0" sx="1264" sy="302" w="14" h="9" x="187" y="231" layer="2" colour="#9B7C68" size="4.2">
    <point x="191.5" y="239.5" pressure="0.78"/>
    <point x="191.56" y="237.4" pressure="0.91"/>
    <point x="192.79" y="235.7" pressure="0.99"/>
    <point x="194.88" y="235.96" pressure="0.99"/>
    <point x="195.57" y="237.94" pressure="0.91"/>
    <point x="196.86" y="239.59" pressure="0.78"/>
  </stroke>
  <stroke id="328" atlas="0" sx="1075" sy="302" w="6" h="11" x="0" y="134" layer="2" colour="#8C6443" size="4.2">
    <point x="1.5" y="140.5" pressure="0.91"/>
    <point x="0.43" y="138.69" pressure="0.91"/>
  </stroke>
  <stroke id="329" atlas="0" sx="1954" sy="275" w="23" h="17" x="113" y="21" layer="2" colour="#734B31" size="4.2">
    <point x="117.5" y="31.5" pressure="0.75"/>
    <point x="119.56" y="31.89" pressure="0.84"/>
    <point x="121.33" y="33.03" pressure="0.91"/>
    <point x="122.84" y="31.57" pressure="0.97"/>
    <point x="123.04" y="29.48" pressure="1.0"/>
    <point x="125.14" y="29.52" pressure="1.0"/>
    <point x="127.04" y="28.64" pressure="0.97"/>
    <point x="129.08" y="28.14" pressure="0.91"/>
    <point x="130.97" y="27.22" pressure="0.84"/>
    <point x="131.58" y="25.21" pressure="0.75"/>
  </stroke>
  <stroke id="330" atlas="0" sx="204" sy="275" w="26" h="25" x="230" y="67" layer="2" colour="#A27953" size="4.2">
    <point x="236.5" y="71.5" pressure="0.73"/>
    <point x="236.95" y="73.55" pressure="0.78"/>
    <point x="236.72" y="75.64" pressure="0.83"/>
    <point x="235.87" y="77.56" pressure="0.88"/>
    <point x="235.77" y="79.66" pressure="0.92"/>
    <point x="235.38" y="81.72" pressure="0.96"/>
    <point x="234.46" y="83.61" pressure="0.98"/>
    <point x="234.22" y="85.7" pressure="0.99"/>
    <point x="234.77" y="87.72" pressure="1.0"/>
    <point x="236.87" y="87.62" pressure="0.99"/>
    <point x="238.9" y="87.09" pressure="0.98"/>
    <point x="240.96" y="86.72" pressure="0.96"/>
    <point x="243.04" y="86.42" pressure="0.92"/>
    <point x="245.11" y="86.03" pressure="0.88"/>
    <point x="247.18" y="85.7" pressure="0.83"/>
    <point x="249.27" y="85.94" pressure="0.78"/>
    <point x="251.2" y="86.77" pressure="0.73"/>
  </stroke>
  <stroke id="331" atlas="0" sx="68" sy="302" w="11" h="17" x="198" y="153" layer="2" colour="#C39168" size="4.2">
    <point x="204.5" y="165.5" pressure="0.79"/>
    <point x="203.97" y="163.47" pressure="0.94"/>
    <point x="203.63" y="161.4" pressure="1.0"/>
    <point x="203.41" y="159.31" pressure="0.94"/>
    <point x="202.75" y="157.31" pressure="0.79"/>
  </stroke>
  <stroke id="332" atlas="0" sx="237" sy="302" w="13" h="16" x="243" y="202" layer="2" colour="#8C715E" size="4.2">
    <point x="251.5" y="213.5" pressure="0.79"/>
    <point x="250.31" y="211.77" pressure="0.94"/>
    <point x="248.9" y="210.22" pressure="1.0"/>
    <point x="247.76" y="208.45" pressure="0.94"/>
    <point x="247.28" y="206.41" pressure="0.79"/>
  </stroke>
  <stroke id="333" atlas="0" sx="192" sy="302" w="15" h="16" x="254" y="61" layer="2" colour="#A88263" size="4.2">
    <point x="259.5" y="65.5" pressure="0.76"/>
    <point x="260.88" y="67.08" pressure="0.87"/>
    <point x="261.69" y="69.02" pressure="0.95"/>
    <point x="263.75" y="69.38" pressure="0.99"/>
    <point x="263.56" y="71.47" pressure="0.99"/>
    <point x="261.67" y="72.37" pressure="0.95"/>
    <point x="259.72" y="71.59" pressure="0.87"/>
    <point x="257.97" y="70.42" pressure="0.76"/>
  </stroke>
  <stroke id="334" atlas="0" sx="1360" sy="302" w="5" h="9" x="0" y="104" layer="2" colour="#927054" size="4.2">
    <point x="0.5" y="108.5" pressure="1.0"/>
  </stroke>
  <stroke id="335" atlas="0" sx="277" sy="302" w="11" h="16" x="0" y="186" layer="3" colour="#8B674D" size="2.1">
    <point x="0.5" y="198.5" pressure="0.73"/>
    <point x="1.52" y="198.26" pressure="0.78"/>
    <point x="2.53" y="197.96" pressure="0.83"/>
    <point x="2.72" y="196.93" pressure="0.88"/>
    <point x="3.65" y="196.44" pressure="0.92"/>
    <point x="4.65" y="196.13" pressure="0.96"/>
    <point x="5.63" y="195.75" pressure="0.98"/>
    <point x="6.5" y="195.15" pressure="0.99"/>
    <point x="7.46" y="194.73" pressure="1.0"/>
    <point x="7.61" y="193.69" pressure="0.99"/>
    <point x="6.74" y="193.09" pressure="0.98"/>
    <point x="5.86" y="192.52" pressure="0.96"/>
    <point x="4.9" y="192.1" pressure="0.92"/>
    <point x="3.96" y="191.63" pressure="0.88"/>
    <point x="3.45" y="190.71" pressure="0.83"/>
    <point x="2.8" y="189.89" pressure="0.78"/>
    <point x="2.22" y="189.02" pressure="0.73"/>
  </stroke>
  <stroke id="336" atlas="0" sx="1320" sy="302" w="11" h="9" x="103" y="180" layer="3" colour="#CBA380" size="2.1">
    <point x="110.5" y="184.5" pressure="0.78"/>
    <point x="109.49" y="184.21" pressure="0.91"/>
    <point x="108.48" y="183.93" pressure="0.99"/>
    <point x="107.46" y="184.19" pressure="0.99"/>
    <point x="106.66" y="184.87" pressure="0.91"/>
    <point x="106.09" y="185.75" pressure="0.78"/>
  </stroke>
  <stroke id="337" atlas="0" sx="1161" sy="302" w="10" h="10" x="237" y="192" layer="3" colour="#997D68" size="2.1">
    <point x="242.5" y="196.5" pressure="0.77"/>
    <point x="241.61" y="195.94" pressure="0.89"/>
    <point x="240.56" y="195.94" pressure="0.97"/>
    <point x="240.48" y="196.98" pressure="1.0"/>
    <point x="241.29" y="197.65" pressure="0.97"/>
    <point x="242.29" y="197.95" pressure="0.89"/>
    <point x="243.28" y="198.3" pressure="0.77"/>
  </stroke>
  <stroke id="338" atlas="0" sx="1753" sy="275" w="13" h="18" x="264" y="77" layer="3" colour="#A3917D" size="2.1">
    <point x="273.5" y="80.5" pressure="0.73"/>
    <point x="273.79" y="81.51" pressure="0.78"/>
    <point x="272.99" y="82.2" pressure="0.83"/>
    <point x="272.17" y="82.85" pressure="0.88"/>
    <point x="271.35" y="83.5" pressure="0.92"/>
    <point x="271.93" y="84.38" pressure="0.96"/>
    <point x="272.39" y="85.32" pressure="0.98"/>
    <point x="272.55" y="86.36" pressure="0.99"/>
    <point x="271.74" y="87.03" pressure="1.0"/>
    <point x="270.69" y="86.94" pressure="0.99"/>
    <point x="269.69" y="87.25" pressure="0.98"/>
    <point x="268.66" y="87.44" pressure="0.96"/>
    <point x="267.85" y="88.11" pressure="0.92"/>
    <point x="268.17" y="89.11" pressure="0.88"/>
    <point x="268.76" y="89.98" pressure="0.83"/>
    <point x="269.34" y="90.85" pressure="0.78"/>
    <point x="269.89" y="91.74" pressure="0.73"/>
  </stroke>
  <stroke id="339" atlas="0" sx="1388" sy="302" w="19" h="8" x="238" y="0" layer="3" colour="#A27F6C" size="2.1">
    <point x="241.5" y="0.5" pressure="0.73"/>
    <point x="242.41" y="1.02" pressure="0.8"/>
    <point x="242.95" y="1.92" pressure="0.86"/>
    <point x="243.48" y="2.83" pressure="0.91"/>
    <point x="244.4" y="3.34" pressure="0.95"/>
    <point x="245.44" y="3.47" pressure="0.98"/>
    <point x="246.48" y="3.58" pressure="1.0"/>
    <point x="247.53" y="3.64" pressure="1.0"/>
    <point x="248.58" y="3.58" pressure="0.98"/>
    <point x="249.62" y="3.73" pressure="0.95"/>
    <point x="250.66" y="3.83" pressure="0.91"/>
    <point x="251.64" y="3.45" pressure="0.86"/>
    <point x="252.68" y="3.33" pressure="0.8"/>
    <point x="253.38" y="4.11" pressure="0.73"/>
  </stroke>
  <stroke id="340" atlas="0" sx="673" sy="302" w="10" h="13" x="110" y="24" layer="3" colour="#845C42" size="2.1">
    <point x="116.5" y="33.5" pressure="0.76"/>
    <point x="116.25" y="32.48" pressure="0.87"/>
    <point x="115.36" y="31.91" pressure="0.95"/>
    <point x="115.23" y="30.87" pressure="0.99"/>
    <point x="115.2" y="29.82" pressure="0.99"/>
    <point x="114.59" y="28.97" pressure="0.95"/>
    <point x="113.73" y="28.36" pressure="0.87"/>
    <point x="113.18" y="27.47" pressure="0.76"/>
  </stroke>
  <stroke id="341" atlas="0" sx="1663" sy="302" w="7" h="4" x="102" y="236" layer="3" colour="#A58070" size="2.1">
    <point x="105.5" y="239.5" pressure="1.0"/>
  </stroke>
  <stroke id="342" atlas="0" sx="1566" sy="302" w="15" h="6" x="207" y="0" layer="3" colour="#996D48" size="2.1">
    <point x="218.5" y="0.5" pressure="0.75"/>
    <point x="217.85" y="1.32" pressure="0.85"/>
    <point x="216.93" y="1.83" pressure="0.93"/>
    <point x="215.91" y="2.08" pressure="0.98"/>
    <point x="214.86" y="1.98" pressure="1.0"/>
    <point x="213.82" y="1.92" pressure="0.98"/>
    <point x="212.79" y="1.69" pressure="0.93"/>
    <point x="211.77" y="1.43" pressure="0.85"/>
    <point x="210.79" y="1.8" pressure="0.75"/>
  </stroke>
  <stroke id="343" atlas="0" sx="1056" sy="302" w="9" h="11" x="135" y="5" layer="3" colour="#6F4C30" size="2.1">
    <point x="138.5" y="8.5" pressure="0.77"/>
    <point x="139.54" y="8.39" pressure="0.89"/>
    <point x="140.18" y="9.22" pressure="0.97"/>
    <point x="139.74" y="10.17" pressure="1.0"/>
    <point x="138.9" y="10.8" pressure="0.97"/>
    <point x="138.0" y="11.34" pressure="0.89"/>
    <point x="138.52" y="12.25" pressure="0.77"/>
  </stroke>
  <stroke id="344" atlas="0" sx="1654" sy="302" w="8" h="4" x="126" y="236" layer="3" colour="#A17C6A" size="2.1">
    <point x="130.5" y="239.5" pressure="0.91"/>
    <point x="129.45" y="239.5" pressure="0.91"/>
  </stroke>
  <stroke id="345" atlas="0" sx="1279" sy="302" w="14" h="9" x="239" y="192" layer="3" colour="#9B7F6A" size="2.1">
    <point x="242.5" y="195.5" pressure="0.76"/>
    <point x="243.54" y="195.64" pressure="0.87"/>
    <point x="244.55" y="195.94" pressure="0.95"/>
    <point x="245.54" y="196.28" pressure="0.99"/>
    <point x="246.46" y="196.78" pressure="0.99"/>
    <point x="247.46" y="197.12" pressure="0.95"/>
    <point x="248.51" y="197.11" pressure="0.87"/>
    <point x="249.54" y="196.94" pressure="0.76"/>
  </stroke>
  <stroke id="346" atlas="0" sx="684" sy="302" w="9" h="13" x="66" y="132" layer="3" colour="#7F4927" size="2.1">
    <point x="70.5" y="135.5" pressure="0.75"/>
    <point x="71.5" y="135.82" pressure="0.84"/>
    <point x="71.34" y="136.86" pressure="0.91"/>
    <point x="70.3" y="137.0" pressure="0.97"/>
    <point x="70.25" y="138.05" pressure="1.0"/>
    <point x="70.72" y="138.99" pressure="1.0"/>
    <point x="71.19" y="139.93" pressure="0.97"/>
    <point x="71.65" y="140.87" pressure="0.91"/>
    <point x="70.88" y="141.58" pressure="0.84"/>
    <point x="69.9" y="141.22" pressure="0.75"/>
  </stroke>
  <stroke id="347" atlas="0" sx="1582" sy="302" w="10" h="6" x="242" y="0" layer="3" colour="#A98577" size="2.1">
    <point x="245.5" y="0.5" pressure="0.79"/>
    <point x="245.81" y="1.5" pressure="0.94"/>
    <point x="246.47" y="2.32" pressure="1.0"/>
    <point x="247.5" y="2.51" pressure="0.94"/>
    <point x="248.54" y="2.61" pressure="0.79"/>
  </stroke>
  <stroke id="348" atlas="0" sx="1017" sy="302" w="12" h="11" x="204" y="215" layer="3" colour="#875E40" size="2.1">
    <point x="212.5" y="222.5" pressure="0.76"/>
    <point x="211.46" y="222.64" pressure="0.87"/>
    <point x="210.53" y="222.15" pressure="0.95"/>
    <point x="209.62" y="221.64" pressure="0.99"/>
    <point x="209.35" y="220.62" pressure="0.99"/>
    <point x="208.76" y="219.75" pressure="0.95"/>
    <point x="208.02" y="219.0" pressure="0.87"/>
    <point x="207.29" y="218.25" pressure="0.76"/>
  </stroke>
  <stroke id="349" atlas="0" sx="1149" sy="302" w="11" h="10" x="234" y="190" layer="3" colour="#9B7F6A" size="2.1">
    <point x="241.5" y="196.5" pressure="0.78"/>
    <point x="240.51" y="196.14" pressure="0.91"/>
    <point x="239.71" y="195.47" pressure="0.99"/>
    <point x="239.06" y="194.64" pressure="0.99"/>
    <point x="238.05" y="194.34" pressure="0.91"/>
    <point x="237.24" y="193.68" pressure="0.78"/>
  </stroke>
  <stroke id="350" atlas="0" sx="1135" sy="302" w="13" h="10" x="100" y="42" layer="3" colour="#83532D" size="2.1">
    <point x="103.5" y="45.5" pressure="0.76"/>
    <point x="104.44" y="45.97" pressure="0.87"/>
    <point x="105.14" y="46.75" pressure="0.95"/>
    <point x="106.02" y="47.33" pressure="0.99"/>
    <point x="106.86" y="47.96" pressure="0.99"/>
    <point x="107.7" y="48.58" pressure="0.95"/>
    <point x="108.7" y="48.25" pressure="0.87"/>
    <point x="109.72" y="47.99" pressure="0.76"/>
  </stroke>
  <stroke id="351" atlas="0" sx="1214" sy="302" w="8" h="10" x="66" y="132" layer="3" colour="#7C4624" size="2.1">
    <point x="69.5" y="135.5" pressure="0.79"/>
    <point x="70.25" y="136.24" pressure="0.94"/>
    <point x="69.63" y="137.09" pressure="1.0"/>
    <point x="70.32" y="137.88" pressure="0.94"/>
    <point x="70.27" y="138.93" pressure="0.79"/>
  </stroke>
  <stroke id="352" atlas="0" sx="1671" sy="302" w="7" h="4" x="186" y="236" layer="3" colour="#9C7D69" size="2.1">
    <point x="189.5" y="239.5" pressure="1.0"/>
  </stroke>
  <stroke id="353" atlas="0" sx="805" sy="302" w="14" h="12" x="81" y="67" layer="3" colour="#96603C" size="2.1">
    <point x="85.5" y="75.5" pressure="0.74"/>
    <point x="84.77" y="74.75" pressure="0.82"/>
    <point x="84.21" y="73.86" pressure="0.9"/>
    <point x="84.47" y="72.84" pressure="0.95"/>
    <point x="85.25" y="72.13" pressure="0.99"/>
    <point x="86.2" y="71.7" pressure="1.0"/>
    <point x="87.21" y="71.4" pressure="0.99"/>
    <point x="88.16" y="70.95" pressure="0.95"/>
    <point x="89.16" y="70.64" pressure="0.9"/>
    <point x="90.18" y="70.36" pressure="0.82"/>
    <point x="91.19" y="70.08" pressure="0.74"/>
  </stroke>
  <stroke id="354" atlas="0" sx="789" sy="302" w="15" h="12" x="73" y="199" layer="3" colour="#8C6047" size="2.1">
    <point x="84.5" y="205.5" pressure="0.73"/>
    <point x="83.47" y="205.32" pressure="0.78"/>
    <point x="82.55" y="204.81" pressure="0.83"/>
    <point x="81.62" y="204.32" pressure="0.88"/>
    <point x="80.76" y="203.71" pressure="0.92"/>
    <point x="79.76" y="203.41" pressure="0.96"/>
    <point x="78.75" y="203.11" pressure="0.98"/>
    <point x="77.73" y="202.85" pressure="0.99"/>
    <point x="76.78" y="203.29" pressure="1.0"/>
    <point x="77.02" y="204.31" pressure="0.99"/>
    <point x="78.0" y="204.69" pressure="0.98"/>
    <point x="78.94" y="205.16" pressure="0.96"/>
    <point x="79.96" y="205.42" pressure="0.92"/>
    <point x="80.98" y="205.67" pressure="0.88"/>
    <point x="81.93" y="206.12" pressure="0.83"/>
    <point x="82.66" y="206.87" pressure="0.78"/>
    <point x="83.68" y="207.13" pressure="0.73"/>
  </stroke>
  <stroke id="355" atlas="0" sx="1248" sy="302" w="15" h="9" x="74" y="203" layer="3" colour="#9D755C" size="2.1">
    <point x="85.5" y="206.5" pressure="0.75"/>
    <point x="84.5" y="206.83" pressure="0.85"/>
    <point x="83.5" y="207.14" pressure="0.93"/>
    <point x="82.51" y="207.48" pressure="0.98"/>
    <point x="81.5" y="207.76" pressure="1.0"/>
    <point x="80.47" y="207.99" pressure="0.98"/>
    <point x="79.42" y="208.0" pressure="0.93"/>
    <point x="78.39" y="208.18" pressure="0.85"/>
    <point x="77.34" y="208.17" pressure="0.75"/>
  </stroke>
  <stroke id="356" atlas="0" sx="1030" sy="302" w="12" h="11" x="277" y="76" layer="3" colour="#B0A299" size="2.1">
    <point x="282.5" y="82.5" pressure="0.74"/>
    <point x="283.21" y="83.27" pressure="0.82"/>
    <point x="284.26" y="83.28" pressure="0.9"/>
    <point x="285.05" y="82.58" pressure="0.95"/>
    <point x="285.15" y="81.54" pressure="0.99"/>
    <point x="284.89" y="80.52" pressure="1.0"/>
    <point x="284.09" y="79.84" pressure="0.99"/>
    <point x="283.23" y="79.24" pressure="0.95"/>
    <point x="282.21" y="79.48" pressure="0.9"/>
    <point x="281.33" y="80.06" pressure="0.82"/>
    <point x="280.5" y="80.69" pressure="0.74"/>
  </stroke>
  <stroke id="357" atlas="0" sx="1767" sy="275" w="13" h="18" x="192" y="70" layer="3" colour="#BE8D62" size="2.1">
    <point x="201.5" y="83.5" pressure="0.73"/>
    <point x="201.56" y="84.55" pressure="0.78"/>
    <point x="200.55" y="84.83" pressure="0.83"/>
    <point x="199.56" y="84.51" pressure="0.88"/>
    <point x="199.02" y="83.61" pressure="0.92"/>
    <point x="198.26" y="82.88" pressure="0.96"/>
    <point x="198.23" y="81.83" pressure="0.98"/>
    <point x="197.51" y="81.07" pressure="0.99"/>
    <point x="197.62" y="80.03" pressure="1.0"/>
    <point x="197.74" y="78.98" pressure="0.99"/>
    <point x="197.89" y="77.94" pressure="0.98"/>
    <point x="197.86" y="76.9" pressure="0.96"/>
    <point x="197.66" y="75.86" pressure="0.92"/>
    <point x="197.29" y="74.88" pressure="0.88"/>
    <point x="196.92" y="73.9" pressure="0.83"/>
    <point x="195.95" y="73.49" pressure="0.78"/>
    <point x="195.17" y="74.2" pressure="0.73"/>
  </stroke>
  <stroke id="358" atlas="0" sx="1593" sy="302" w="10" h="6" x="243" y="0" layer="3" colour="#AC877E" size="2.1">
    <point x="246.5" y="0.5" pressure="0.79"/>
    <point x="246.96" y="1.44" pressure="0.94"/>
    <point x="247.85" y="2.01" pressure="1.0"/>
    <point x="248.89" y="2.11" pressure="0.94"/>
    <point x="249.94" y="2.2" pressure="0.79"/>
  </stroke>
  <stroke id="359" atlas="0" sx="1223" sy="302" w="8" h="10" x="216" y="170" layer="3" colour="#955F30" size="2.1">
    <point x="220.5" y="173.5" pressure="0.79"/>
    <point x="219.48" y="173.25" pressure="0.94"/>
    <point x="219.2" y="174.26" pressure="1.0"/>
    <point x="219.46" y="175.28" pressure="0.94"/>
    <point x="219.36" y="176.32" pressure="0.79"/>
  </stroke>
  <stroke id="360" atlas="0" sx="1463" sy="302" w="11" h="8" x="50" y="181" layer="3" colour="#91654C" size="2.1">
    <point x="57.5" y="185.5" pressure="0.79"/>
    <point x="56.54" y="185.08" pressure="0.94"/>
    <point x="55.62" y="184.57" pressure="1.0"/>
    <point x="54.59" y="184.37" pressure="0.94"/>
    <point x="53.55" y="184.27" pressure="0.79"/>
  </stroke>
  <stroke id="361" atlas="0" sx="1687" sy="302" w="4" h="4" x="316" y="236" layer="3" colour="#B9A19F" size="2.1">
    <point x="319.5" y="239.5" pressure="1.0"/>
  </stroke>
  <stroke id="362" atlas="0" sx="1194" sy="302" w="9" h="10" x="134" y="2" layer="3" colour="#7A553A" size="2.1">
    <point x="137.5" y="8.5" pressure="0.79"/>
    <point x="137.64" y="7.46" pressure="0.94"/>
    <point x="138.06" y="6.5" pressure="1.0"/>
    <point x="138.88" y="5.84" pressure="0.94"/>
    <point x="139.75" y="5.25" pressure="0.79"/>
  </stroke>
  <stroke id="363" atlas="0" sx="1679" sy="302" w="7" h="4" x="13" y="236" layer="3" colour="#A8846C" size="2.1">
    <point x="16.5" y="239.5" pressure="1.0"/>
  </stroke>
  <stroke id="364" atlas="0" sx="1043" sy="302" w="12" h="11" x="126" y="229" layer="3" colour="#9D7A67" size="2.1">
    <point x="134.5" y="239.5" pressure="0.74"/>
    <point x="134.43" y="238.45" pressure="0.82"/>
    <point x="134.19" y="237.43" pressure="0.9"/>
    <point x="133.69" y="236.51" pressure="0.95"/>
    <point x="132.83" y="235.91" pressure="0.99"/>
    <point x="132.19" y="235.08" pressure="1.0"/>
    <point x="131.54" y="234.25" pressure="0.99"/>
    <point x="131.16" y="233.27" pressure="0.95"/>
    <point x="130.91" y="232.25" pressure="0.9"/>
    <point x="129.86" y="232.25" pressure="0.82"/>
    <point x="129.65" y="233.28" pressure="0.74"/>
  </stroke>
  <stroke id="365" atlas="0" sx="1172" sy="302" w="10" h="10" x="211" y="198" layer="3" colour="#9B765B" size="2.1">
    <point x="214.5" y="204.5" pressure="0.79"/>
    <point x="215.3" y="203.82" pressure="0.94"/>
    <point x="215.95" y="202.99" pressure="1.0"/>
    <point x="216.4" y="202.04" pressure="0.94"/>
    <point x="217.07" y="201.24" pressure="0.79"/>
  </stroke>
  <stroke id="366" atlas="0" sx="893" sy="302" w="18" h="11" x="56" y="114" layer="3" colour="#9C704D" size="2.1">
    <point x="59.5" y="117.5" pressure="0.73"/>
    <point x="60.33" y="118.15" pressure="0.8"/>
    <point x="61.19" y="118.74" pressure="0.86"/>
    <point x="62.08" y="119.3" pressure="0.91"/>
    <point x="63.0" y="119.81" pressure="0.95"/>
    <point x="63.92" y="120.32" pressure="0.98"/>
    <point x="64.8" y="120.88" pressure="1.0"/>
    <point x="65.73" y="121.37" pressure="1.0"/>
    <point x="66.69" y="121.79" pressure="0.98"/>
    <point x="67.73" y="121.62" pressure="0.95"/>
    <point x="68.48" y="120.89" pressure="0.91"/>
    <point x="69.52" y="121.08" pressure="0.86"/>
    <point x="70.12" y="120.22" pressure="0.8"/>
    <point x="69.27" y="119.6" pressure="0.73"/>
  </stroke>
  <stroke id="367" atlas="0" sx="1294" sy="302" w="13" h="9" x="121" y="119" layer="3" colour="#B98F65" size="2.1">
    <point x="130.5" y="124.5" pressure="0.77"/>
    <point x="129.54" y="124.09" pressure="0.89"/>
    <point x="128.49" y="124.04" pressure="0.97"/>
    <point x="127.45" y="123.87" pressure="1.0"/>
    <point x="126.49" y="123.45" pressure="0.97"/>
    <point x="125.62" y="122.86" pressure="0.89"/>
    <point x="124.57" y="122.85" pressure="0.77"/>
  </stroke>
  <stroke id="368" atlas="0" sx="1511" sy="302" w="4" h="8" x="0" y="50" layer="3" colour="#C0ADA6" size="2.1">
    <point x="0.5" y="54.5" pressure="0.91"/>
    <point x="0.02" y="53.56" pressure="0.91"/>
  </stroke>
  <stroke id="369" atlas="0" sx="1450" sy="302" w="12" h="8" x="36" y="114" layer="3" colour="#B8927B" size="2.1">
    <point x="39.5" y="117.5" pressure="0.78"/>
    <point x="40.55" y="117.55" pressure="0.91"/>
    <point x="41.53" y="117.93" pressure="0.99"/>
    <point x="42.37" y="118.55" pressure="0.99"/>
    <point x="43.39" y="118.8" pressure="0.91"/>
    <point x="44.44" y="118.72" pressure="0.78"/>
  </stroke>
  <stroke id="370" atlas="0" sx="1475" sy="302" w="11" h="8" x="26" y="188" layer="3" colour="#B29287" size="2.1">
    <point x="29.5" y="192.5" pressure="0.79"/>
    <point x="30.51" y="192.21" pressure="0.94"/>
    <point x="31.55" y="192.11" pressure="1.0"/>
    <point x="32.56" y="191.81" pressure="0.94"/>
    <point x="33.6" y="191.66" pressure="0.79"/>
  </stroke>
  <stroke id="371" atlas="0" sx="912" sy="302" w="18" h="11" x="302" y="71" layer="3" colour="#715D54" size="2.1">
    <point x="305.5" y="76.5" pressure="0.73"/>
    <point x="306.43" y="76.01" pressure="0.79"/>
    <point x="307.4" y="75.61" pressure="0.84"/>
    <point x="308.43" y="75.44" pressure="0.89"/>
    <point x="309.47" y="75.24" pressure="0.93"/>
    <point x="310.48" y="74.97" pressure="0.96"/>
    <point x="311.48" y="74.64" pressure="0.99"/>
    <point x="312.5" y="74.4" pressure="1.0"/>
    <point x="313.54" y="74.53" pressure="1.0"/>
    <point x="314.48" y="75.0" pressure="0.99"/>
    <point x="315.36" y="75.57" pressure="0.96"/>
    <point x="316.36" y="75.91" pressure="0.93"/>
    <point x="317.26" y="76.45" pressure="0.89"/>
    <point x="317.99" y="77.2" pressure="0.84"/>
    <point x="318.82" y="77.84" pressure="0.79"/>
    <point x="319.66" y="78.47" pressure="0.73"/>
  </stroke>
  <stroke id="372" atlas="0" sx="694" sy="302" w="8" h="13" x="164" y="107" layer="3" colour="#C59976" size="2.1">
    <point x="168.5" y="116.5" pressure="0.77"/>
    <point x="168.74" y="115.48" pressure="0.89"/>
    <point x="168.81" y="114.43" pressure="0.97"/>
    <point x="168.16" y="113.6" pressure="1.0"/>
    <point x="167.83" y="112.61" pressure="0.97"/>
    <point x="167.91" y="111.56" pressure="0.89"/>
    <point x="167.25" y="110.75" pressure="0.77"/>
  </stroke>
  <stroke id="373" atlas="0" sx="1332" sy="302" w="11" h="9" x="61" y="158" layer="3" colour="#9A6B51" size="2.1">
    <point x="64.5" y="161.5" pressure="0.78"/>
    <point x="65.54" y="161.67" pressure="0.91"/>
    <point x="66.57" y="161.82" pressure="0.99"/>
    <point x="67.55" y="162.2" pressure="0.99"/>
    <point x="67.69" y="163.24" pressure="0.91"/>
    <point x="68.73" y="163.13" pressure="0.78"/>
  </stroke>
  <stroke id="374" atlas="0" sx="1344" sy="302" w="9" h="9" x="127" y="87" layer="3" colour="#674D28" size="2.1">
    <point x="132.5" y="92.5" pressure="0.79"/>
    <point x="131.48" y="92.74" pressure="0.94"/>
    <point x="130.84" y="91.91" pressure="1.0"/>
    <point x="131.42" y="91.04" pressure="0.94"/>
    <point x="130.69" y="90.28" pressure="0.79"/>
  </stroke>
  <stroke id="375" atlas="0" sx="1487" sy="302" w="11" h="8" x="45" y="120" layer="3" colour="#B58F78" size="2.1">
    <point x="52.5" y="123.5" pressure="0.78"/>
    <point x="52.02" y="124.43" pressure="0.91"/>
    <point x="50.99" y="124.24" pressure="0.99"/>
    <point x="50.04" y="123.78" pressure="0.99"/>
    <point x="49.01" y="123.96" pressure="0.91"/>
    <point x="48.01" y="124.28" pressure="0.78"/>
  </stroke>
  <stroke id="376" atlas="0" sx="856" sy="302" w="8" h="12" x="216" y="171" layer="3" colour="#A16C3A" size="2.1">
    <point x="220.5" y="174.5" pressure="0.78"/>
    <point x="219.87" y="175.34" pressure="0.91"/>
    <point x="219.77" y="176.38" pressure="0.99"/>
    <point x="219.95" y="177.42" pressure="0.99"/>
    <point x="220.29" y="178.41" pressure="0.91"/>
    <point x="219.85" y="179.37" pressure="0.78"/>
  </stroke>
  <stroke id="377" atlas="0" sx="1106" sy="302" w="14" h="10" x="259" y="12" layer="3" colour="#A47474" size="2.1">
    <point x="269.5" y="18.5" pressure="0.75"/>
    <point x="268.47" y="18.28" pressure="0.85"/>
    <point x="267.43" y="18.13" pressure="0.93"/>
    <point x="266.41" y="17.92" pressure="0.98"/>
    <point x="265.43" y="17.54" pressure="1.0"/>
    <point x="264.39" y="17.4" pressure="0.98"/>
    <point x="263.34" y="17.37" pressure="0.93"/>
    <point x="262.68" y="16.55" pressure="0.85"/>
    <point x="263.25" y="15.67" pressure="0.75"/>
  </stroke>
  <stroke id="378" atlas="0" sx="1204" sy="302" w="9" h="10" x="253" y="54" layer="3" colour="#AF8B71" size="2.1">
    <point x="256.5" y="57.5" pressure="0.79"/>
    <point x="256.87" y="58.48" pressure="0.94"/>
    <point x="257.77" y="59.03" pressure="1.0"/>
    <point x="258.37" y="59.88" pressure="0.94"/>
    <point x="257.89" y="60.82" pressure="0.79"/>
  </stroke>
  <stroke id="379" atlas="0" sx="1499" sy="302" w="11" h="8" x="223" y="145" layer="3" colour="#83562C" size="2.1">
    <point x="230.5" y="149.5" pressure="0.79"/>
    <point x="229.52" y="149.14" pressure="0.94"/>
    <point x="228.47" y="149.17" pressure="1.0"/>
    <point x="227.5" y="148.76" pressure="0.94"/>
    <point x="226.91" y="149.64" pressure="0.79"/>
  </stroke>
  <stroke id="380" atlas="0" sx="1082" sy="302" w="5" h="11" x="0" y="67" layer="3" colour="#B39C96" size="2.1">
    <point x="0.5" y="74.5" pressure="0.79"/>
    <point x="0.8" y="73.49" pressure="0.94"/>
    <point x="1.12" y="72.49" pressure="1.0"/>
    <point x="1.12" y="71.44" pressure="0.94"/>
    <point x="0.72" y="70.48" pressure="0.79"/>
  </stroke>
  <stroke id="381" atlas="0" sx="820" sy="302" w="14" h="12" x="29" y="113" layer="3" colour="#B7937B" size="2.1">
    <point x="39.5" y="118.5" pressure="0.73"/>
    <point x="38.69" y="117.83" pressure="0.79"/>
    <point x="38.32" y="116.85" pressure="0.84"/>
    <point x="37.27" y="116.85" pressure="0.89"/>
    <point x="36.22" y="116.85" pressure="0.93"/>
    <point x="35.17" y="116.85" pressure="0.96"/>
    <point x="34.13" y="116.7" pressure="0.99"/>
    <point x="33.14" y="117.04" pressure="1.0"/>
    <point x="32.91" y="118.06" pressure="1.0"/>
    <point x="33.61" y="118.84" pressure="0.99"/>
    <point x="34.45" y="119.47" pressure="0.96"/>
    <point x="35.49" y="119.36" pressure="0.93"/>
    <point x="35.83" y="120.35" pressure="0.89"/>
    <point x="36.6" y="121.06" pressure="0.84"/>
    <point x="37.55" y="121.52" pressure="0.79"/>
    <point x="38.58" y="121.35" pressure="0.73"/>
  </stroke>
  <stroke id="382" atlas="0" sx="835" sy="302" w="10" h="12" x="72" y="83" layer="3" colour="#BC916F" size="2.1">
    <point x="77.5" y="87.5" pressure="0.75"/>
    <point x="77.07" y="86.54" pressure="0.85"/>
    <point x="76.07" y="86.21" pressure="0.93"/>
    <point x="75.69" y="87.18" pressure="0.98"/>
    <point x="76.14" y="88.13" pressure="1.0"/>
    <point x="75.81" y="89.13" pressure="0.98"/>
    <point x="76.66" y="89.75" pressure="0.93"/>
    <point x="77.4" y="90.49" pressure="0.85"/>
    <point x="78.1" y="91.27" pressure="0.75"/>
  </stroke>
  <stroke id="383" atlas="0" sx="80" sy="302" w="11" h="17" x="144" y="144" layer="3" colour="#8D5C33" size="2.1">
    <point x="151.5" y="147.5" pressure="0.73"/>
    <point x="150.66" y="148.13" pressure="0.8"/>
    <point x="150.28" y="149.11" pressure="0.86"/>
    <point x="149.23" y="149.24" pressure="0.91"/>
    <point x="149.19" y="150.29" pressure="0.95"/>
    <point x="148.54" y="151.11" pressure="0.98"/>
    <point x="147.69" y="151.73" pressure="1.0"/>
    <point x="147.22" y="152.67" pressure="1.0"/>
    <point x="147.43" y="153.69" pressure="0.98"/>
    <point x="148.12" y="154.49" pressure="0.95"/>
    <point x="148.05" y="155.53" pressure="0.91"/>
    <point x="148.88" y="156.17" pressure="0.86"/>
    <point x="149.19" y="157.18" pressure="0.8"/>
    <point x="150.15" y="157.59" pressure="0.73"/>
  </stroke>
  <stroke id="384" atlas="0" sx="1561" sy="302" w="4" h="7" x="0" y="194" layer="3" colour="#734E34" size="2.1">
    <point x="0.5" y="197.5" pressure="1.0"/>
  </stroke>
  <stroke id="385" atlas="0" sx="1183" sy="302" w="10" h="10" x="233" y="70" layer="3" colour="#B08D71" size="2.1">
    <point x="239.5" y="74.5" pressure="0.78"/>
    <point x="239.01" y="73.57" pressure="0.91"/>
    <point x="237.96" y="73.56" pressure="0.99"/>
    <point x="237.92" y="74.61" pressure="0.99"/>
    <point x="237.31" y="75.47" pressure="0.91"/>
    <point x="236.84" y="76.4" pressure="0.78"/>
  </stroke>
  <stroke id="386" atlas="0" sx="865" sy="302" w="8" h="12" x="141" y="104" layer="3" colour="#2A130B" size="2.1">
    <point x="144.5" y="112.5" pressure="0.78"/>
    <point x="144.52" y="111.45" pressure="0.91"/>
    <point x="145.11" y="110.58" pressure="0.99"/>
    <point x="145.85" y="109.83" pressure="0.99"/>
    <point x="145.35" y="108.91" pressure="0.91"/>
    <point x="144.96" y="107.93" pressure="0.78"/>
  </stroke>
  <stroke id="387" atlas="0" sx="1066" sy="302" w="8" h="11" x="224" y="22" layer="3" colour="#754E2F" size="2.1">
    <point x="227.5" y="29.5" pressure="0.79"/>
    <point x="227.62" y="28.46" pressure="0.94"/>
    <point x="227.81" y="27.42" pressure="1.0"/>
    <point x="227.99" y="26.39" pressure="0.94"/>
    <point x="228.74" y="25.65" pressure="0.79"/>
  </stroke>
  <stroke id="388" atlas="0" sx="846" sy="302" w="9" h="12" x="98" y="14" layer="3" colour="#7C563F" size="2.1">
    <point x="103.5" y="17.5" pressure="0.78"/>
    <point x="103.26" y="18.52" pressure="0.91"/>
    <point x="102.72" y="19.42" pressure="0.99"/>
    <point x="102.21" y="20.34" pressure="0.99"/>
    <point x="101.59" y="21.19" pressure="0.91"/>
    <point x="102.07" y="22.12" pressure="0.78"/>
  </stroke>
  <stroke id="389" atlas="0" sx="555" sy="302" w="13" h="14" x="126" y="81" layer="3" colour="#624823" size="2.1">
    <point x="132.5" y="91.5" pressure="0.73"/>
    <point x="131.55" y="91.06" pressure="0.79"/>
    <point x="130.82" y="90.3" pressure="0.85"/>
    <point x="130.94" y="89.26" pressure="0.9"/>
    <point x="131.24" y="88.25" pressure="0.94"/>
    <point x="130.28" y="87.82" pressure="0.97"/>
    <point x="129.49" y="87.14" pressure="0.99"/>
    <point x="129.92" y="86.18" pressure="1.0"/>
    <point x="130.39" y="85.24" pressure="0.99"/>
    <point x="131.44" y="85.3" pressure="0.97"/>
    <point x="132.25" y="85.98" pressure="0.94"/>
    <point x="133.24" y="86.31" pressure="0.9"/>
    <point x="134.16" y="85.8" pressure="0.85"/>
    <point x="134.99" y="85.16" pressure="0.79"/>
    <point x="135.82" y="84.51" pressure="0.73"/>
  </stroke>
  <stroke id="390" atlas="0" sx="1436" sy="302" w="13" h="8" x="247" y="187" layer="3" colour="#A3846F" size="2.1">
    <point x="250.5" y="191.5" pressure="0.77"/>
    <point x="251.54" y="191.65" pressure="0.89"/>
    <point x="252.58" y="191.79" pressure="0.97"/>
    <point x="253.63" y="191.73" pressure="1.0"/>
    <point x="254.66" y="191.52" pressure="0.97"/>
    <point x="255.66" y="191.21" pressure="0.89"/>
    <point x="256.58" y="190.7" pressure="0.77"/>
  </stroke>
</painting>
