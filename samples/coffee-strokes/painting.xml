<?xml version="1.0" encoding="UTF-8"?>
<painting version="1" width="320" height="240" image="painting.png">
  <atlas id="0" file="strokes-0.png"/>
  <stroke id="0" atlas="0" sx="1446" sy="139" w="112" h="73" x="57" y="93" layer="0" colour="#A11D08" size="16.24">
    <point x="67.5" y="155.5" pressure="0.73"/>
    <point x="71.2" y="148.27" pressure="0.79"/>
    <point x="75.2" y="141.21" pressure="0.85"/>
    <point x="80.06" y="134.7" pressure="0.9"/>
    <point x="85.44" y="128.62" pressure="0.94"/>
    <point x="91.18" y="122.88" pressure="0.97"/>
    <point x="96.31" y="116.58" pressure="0.99"/>
    <point x="102.81" y="111.71" pressure="1.0"/>
    <point x="110.41" y="108.87" pressure="0.99"/>
    <point x="118.46" y="107.79" pressure="0.97"/>
    <point x="126.19" y="105.29" pressure="0.94"/>
    <point x="134.24" y="104.24" pressure="0.9"/>
    <point x="142.36" y="104.2" pressure="0.85"/>
    <point x="150.45" y="104.93" pressure="0.79"/>
    <point x="158.52" y="105.75" pressure="0.73"/>
  </stroke>
  <stroke id="1" atlas="0" sx="552" sy="0" w="80" h="109" x="51" y="3" layer="0" colour="#FFB463" size="16.24">
    <point x="120.5" y="101.5" pressure="0.73"/>
    <point x="113.42" y="97.53" pressure="0.79"/>
    <point x="106.33" y="93.56" pressure="0.85"/>
    <point x="99.41" y="89.32" pressure="0.9"/>
    <point x="93.17" y="84.12" pressure="0.94"/>
    <point x="87.41" y="78.4" pressure="0.97"/>
    <point x="82.33" y="72.07" pressure="0.99"/>
    <point x="78.07" y="65.15" pressure="1.0"/>
    <point x="74.74" y="57.74" pressure="0.99"/>
    <point x="69.59" y="51.47" pressure="0.97"/>
    <point x="65.16" y="44.66" pressure="0.94"/>
    <point x="62.96" y="36.85" pressure="0.9"/>
    <point x="62.75" y="28.73" pressure="0.85"/>
    <point x="64.69" y="20.84" pressure="0.79"/>
    <point x="67.56" y="13.25" pressure="0.73"/>
  </stroke>
  <stroke id="2" atlas="0" sx="1872" sy="0" w="52" h="90" x="171" y="96" layer="0" colour="#77422D" size="16.24">
    <point x="206.5" y="175.5" pressure="0.74"/>
    <point x="209.84" y="168.1" pressure="0.82"/>
    <point x="211.67" y="160.19" pressure="0.9"/>
    <point x="211.94" y="152.07" pressure="0.95"/>
    <point x="210.02" y="144.18" pressure="0.99"/>
    <point x="206.64" y="136.8" pressure="1.0"/>
    <point x="202.69" y="129.71" pressure="0.99"/>
    <point x="197.31" y="123.63" pressure="0.95"/>
    <point x="193.88" y="116.26" pressure="0.9"/>
    <point x="188.3" y="110.36" pressure="0.82"/>
    <point x="181.25" y="106.33" pressure="0.74"/>
  </stroke>
  <stroke id="3" atlas="0" sx="1607" sy="0" w="60" h="91" x="49" y="7" layer="0" colour="#9F270E" size="16.24">
    <point x="59.5" y="87.5" pressure="0.74"/>
    <point x="61.78" y="79.71" pressure="0.82"/>
    <point x="66.16" y="72.87" pressure="0.9"/>
    <point x="72.36" y="67.63" pressure="0.95"/>
    <point x="77.5" y="61.33" pressure="0.99"/>
    <point x="81.4" y="54.22" pressure="1.0"/>
    <point x="84.38" y="46.66" pressure="0.99"/>
    <point x="87.19" y="39.04" pressure="0.95"/>
    <point x="90.37" y="31.57" pressure="0.9"/>
    <point x="94.19" y="24.41" pressure="0.82"/>
    <point x="98.58" y="17.58" pressure="0.74"/>
  </stroke>
  <stroke id="4" atlas="0" sx="681" sy="0" w="33" h="106" x="270" y="0" layer="0" colour="#BA7243" size="16.24">
    <point x="281.5" y="8.5" pressure="0.74"/>
    <point x="280.86" y="16.59" pressure="0.81"/>
    <point x="282.76" y="24.49" pressure="0.88"/>
    <point x="282.39" y="32.6" pressure="0.94"/>
    <point x="284.26" y="40.5" pressure="0.98"/>
    <point x="287.76" y="47.83" pressure="1.0"/>
    <point x="289.13" y="55.83" pressure="1.0"/>
    <point x="289.48" y="63.95" pressure="0.98"/>
    <point x="291.58" y="71.79" pressure="0.94"/>
    <point x="291.67" y="79.91" pressure="0.88"/>
    <point x="289.26" y="87.66" pressure="0.81"/>
    <point x="288.04" y="95.69" pressure="0.74"/>
  </stroke>
  <stroke id="5" atlas="0" sx="1026" sy="350" w="100" h="36" x="88" y="161" layer="0" colour="#4F0904" size="16.24">
    <point x="98.5" y="184.5" pressure="0.74"/>
    <point x="106.62" y="184.49" pressure="0.82"/>
    <point x="114.74" y="184.71" pressure="0.9"/>
    <point x="122.85" y="184.47" pressure="0.95"/>
    <point x="130.95" y="185.12" pressure="0.99"/>
    <point x="139.03" y="184.32" pressure="1.0"/>
    <point x="146.85" y="182.14" pressure="0.99"/>
    <point x="153.89" y="178.1" pressure="0.95"/>
    <point x="161.76" y="176.06" pressure="0.9"/>
    <point x="169.83" y="175.2" pressure="0.82"/>
    <point x="177.23" y="171.87" pressure="0.74"/>
  </stroke>
  <stroke id="6" atlas="0" sx="266" sy="424" w="31" h="21" x="289" y="219" layer="0" colour="#94532B" size="16.24">
    <point x="300.5" y="236.5" pressure="0.85"/>
    <point x="308.23" y="234.02" pressure="1.0"/>
    <point x="315.34" y="230.09" pressure="0.85"/>
  </stroke>
  <stroke id="7" atlas="0" sx="255" sy="297" w="96" h="51" x="141" y="2" layer="0" colour="#CA8B5E" size="16.24">
    <point x="226.5" y="41.5" pressure="0.74"/>
    <point x="218.4" y="42.0" pressure="0.82"/>
    <point x="210.34" y="41.0" pressure="0.9"/>
    <point x="202.6" y="38.54" pressure="0.95"/>
    <point x="195.25" y="35.09" pressure="0.99"/>
    <point x="188.11" y="31.22" pressure="1.0"/>
    <point x="181.04" y="27.22" pressure="0.99"/>
    <point x="173.92" y="23.32" pressure="0.95"/>
    <point x="166.67" y="19.67" pressure="0.9"/>
    <point x="159.43" y="15.99" pressure="0.82"/>
    <point x="151.86" y="13.04" pressure="0.74"/>
  </stroke>
  <stroke id="8" atlas="0" sx="1296" sy="424" w="23" h="15" x="24" y="225" layer="0" colour="#DAB28A" size="16.24">
    <point x="35.5" y="236.5" pressure="1.0"/>
  </stroke>
  <stroke id="9" atlas="0" sx="222" sy="229" w="67" h="66" x="93" y="0" layer="0" colour="#DBA26E" size="16.24">
    <point x="103.5" y="55.5" pressure="0.75"/>
    <point x="106.1" y="47.81" pressure="0.84"/>
    <point x="109.11" y="40.27" pressure="0.91"/>
    <point x="112.78" y="33.02" pressure="0.97"/>
    <point x="117.22" y="26.23" pressure="1.0"/>
    <point x="122.4" y="19.97" pressure="1.0"/>
    <point x="128.26" y="14.35" pressure="0.97"/>
    <point x="134.74" y="9.45" pressure="0.91"/>
    <point x="141.73" y="5.32" pressure="0.84"/>
    <point x="149.06" y="1.83" pressure="0.75"/>
  </stroke>
  <stroke id="10" atlas="0" sx="324" sy="139" w="66" h="85" x="33" y="34" layer="0" colour="#C42E11" size="16.24">
    <point x="43.5" y="108.5" pressure="0.74"/>
    <point x="45.14" y="100.55" pressure="0.82"/>
    <point x="48.07" y="92.97" pressure="0.9"/>
    <point x="52.33" y="86.06" pressure="0.95"/>
    <point x="55.37" y="78.53" pressure="0.99"/>
    <point x="59.11" y="71.33" pressure="1.0"/>
    <point x="63.99" y="64.84" pressure="0.99"/>
    <point x="69.69" y="59.05" pressure="0.95"/>
    <point x="75.45" y="53.33" pressure="0.9"/>
    <point x="82.63" y="49.54" pressure="0.82"/>
    <point x="88.73" y="44.17" pressure="0.74"/>
  </stroke>
  <stroke id="11" atlas="0" sx="575" sy="391" w="26" h="30" x="222" y="0" layer="0" colour="#AA5B2C" size="16.24">
    <point x="236.5" y="18.5" pressure="0.85"/>
    <point x="235.48" y="10.44" pressure="1.0"/>
    <point x="233.37" y="2.6" pressure="0.85"/>
  </stroke>
  <stroke id="12" atlas="0" sx="586" sy="350" w="93" h="37" x="111" y="0" layer="0" colour="#CB692E" size="16.24">
    <point x="193.5" y="2.5" pressure="0.74"/>
    <point x="190.05" y="9.85" pressure="0.82"/>
    <point x="184.53" y="15.8" pressure="0.9"/>
    <point x="177.59" y="20.03" pressure="0.95"/>
    <point x="169.97" y="22.82" pressure="0.99"/>
    <point x="161.99" y="24.34" pressure="1.0"/>
    <point x="153.9" y="24.97" pressure="0.99"/>
    <point x="145.78" y="25.03" pressure="0.95"/>
    <point x="137.66" y="24.75" pressure="0.9"/>
    <point x="129.54" y="24.7" pressure="0.82"/>
    <point x="121.44" y="25.18" pressure="0.74"/>
  </stroke>
  <stroke id="13" atlas="0" sx="402" sy="350" w="60" h="39" x="190" y="0" layer="0" colour="#CE6E36" size="16.24">
    <point x="239.5" y="28.5" pressure="0.77"/>
    <point x="233.83" y="22.69" pressure="0.89"/>
    <point x="229.17" y="16.03" pressure="0.97"/>
    <point x="223.17" y="10.57" pressure="1.0"/>
    <point x="216.65" y="5.72" pressure="0.97"/>
    <point x="209.02" y="2.96" pressure="0.89"/>
    <point x="200.93" y="2.22" pressure="0.77"/>
  </stroke>
  <stroke id="14" atlas="0" sx="30" sy="424" w="12" h="23" x="308" y="207" layer="0" colour="#B25827" size="16.24">
    <point x="319.5" y="218.5" pressure="1.0"/>
  </stroke>
  <stroke id="15" atlas="0" sx="1275" sy="229" w="83" h="56" x="237" y="4" layer="0" colour="#C46730" size="16.24">
    <point x="247.5" y="14.5" pressure="0.74"/>
    <point x="255.0" y="17.61" pressure="0.82"/>
    <point x="261.17" y="22.89" pressure="0.9"/>
    <point x="266.2" y="29.27" pressure="0.95"/>
    <point x="272.76" y="34.05" pressure="0.99"/>
    <point x="279.9" y="37.91" pressure="1.0"/>
    <point x="287.12" y="41.64" pressure="0.99"/>
    <point x="293.73" y="46.35" pressure="0.95"/>
    <point x="301.44" y="48.9" pressure="0.9"/>
    <point x="309.54" y="49.43" pressure="0.82"/>
    <point x="317.57" y="48.21" pressure="0.74"/>
  </stroke>
  <stroke id="16" atlas="0" sx="437" sy="424" w="69" h="19" x="16" y="0" layer="0" colour="#110C06" size="16.24">
    <point x="26.5" y="2.5" pressure="0.77"/>
    <point x="34.47" y="4.04" pressure="0.89"/>
    <point x="42.19" y="6.56" pressure="0.97"/>
    <point x="50.3" y="6.92" pressure="1.0"/>
    <point x="58.35" y="5.83" pressure="0.97"/>
    <point x="66.21" y="3.79" pressure="0.89"/>
    <point x="73.79" y="0.88" pressure="0.77"/>
  </stroke>
  <stroke id="17" atlas="0" sx="1723" sy="0" w="83" h="90" x="111" y="91" layer="0" colour="#3A0B06" size="16.24">
    <point x="121.5" y="170.5" pressure="0.74"/>
    <point x="125.12" y="163.23" pressure="0.81"/>
    <point x="128.85" y="156.02" pressure="0.87"/>
    <point x="132.55" y="148.79" pressure="0.92"/>
    <point x="135.43" y="141.2" pressure="0.97"/>
    <point x="140.24" y="134.66" pressure="0.99"/>
    <point x="142.85" y="126.97" pressure="1.0"/>
    <point x="147.6" y="120.38" pressure="0.99"/>
    <point x="153.81" y="115.15" pressure="0.97"/>
    <point x="160.89" y="111.17" pressure="0.92"/>
    <point x="168.37" y="108.01" pressure="0.87"/>
    <point x="175.96" y="105.13" pressure="0.81"/>
    <point x="183.42" y="101.92" pressure="0.74"/>
  </stroke>
  <stroke id="18" atlas="0" sx="1180" sy="0" w="86" h="94" x="165" y="146" layer="0" colour="#B53012" size="16.24">
    <point x="240.5" y="156.5" pressure="0.73"/>
    <point x="235.57" y="162.95" pressure="0.8"/>
    <point x="229.72" y="168.58" pressure="0.86"/>
    <point x="225.29" y="175.39" pressure="0.91"/>
    <point x="221.81" y="182.72" pressure="0.95"/>
    <point x="218.49" y="190.13" pressure="0.98"/>
    <point x="215.07" y="197.5" pressure="1.0"/>
    <point x="211.34" y="204.71" pressure="1.0"/>
    <point x="206.99" y="211.57" pressure="0.98"/>
    <point x="201.87" y="217.87" pressure="0.95"/>
    <point x="196.16" y="223.65" pressure="0.91"/>
    <point x="189.87" y="228.78" pressure="0.86"/>
    <point x="183.12" y="233.29" pressure="0.8"/>
    <point x="175.99" y="237.17" pressure="0.73"/>
  </stroke>
  <stroke id="19" atlas="0" sx="1930" sy="297" w="98" h="40" x="107" y="32" layer="0" colour="#AB6533" size="16.24">
    <point x="117.5" y="61.5" pressure="0.74"/>
    <point x="124.47" y="57.33" pressure="0.82"/>
    <point x="131.63" y="53.5" pressure="0.9"/>
    <point x="138.99" y="50.08" pressure="0.95"/>
    <point x="146.59" y="47.22" pressure="0.99"/>
    <point x="154.44" y="45.13" pressure="1.0"/>
    <point x="162.47" y="43.97" pressure="0.99"/>
    <point x="170.59" y="43.83" pressure="0.95"/>
    <point x="178.67" y="44.68" pressure="0.9"/>
    <point x="186.6" y="46.43" pressure="0.82"/>
    <point x="194.33" y="48.92" pressure="0.74"/>
  </stroke>
  <stroke id="20" atlas="0" sx="625" sy="139" w="66" h="83" x="0" y="151" layer="0" colour="#673D28" size="16.24">
    <point x="55.5" y="223.5" pressure="0.74"/>
    <point x="49.8" y="217.72" pressure="0.82"/>
    <point x="44.23" y="211.81" pressure="0.9"/>
    <point x="38.87" y="205.71" pressure="0.95"/>
    <point x="33.78" y="199.39" pressure="0.99"/>
    <point x="29.05" y="192.78" pressure="1.0"/>
    <point x="24.51" y="186.05" pressure="0.99"/>
    <point x="19.95" y="179.33" pressure="0.95"/>
    <point x="16.03" y="172.22" pressure="0.9"/>
    <point x="10.34" y="166.43" pressure="0.82"/>
    <point x="3.55" y="161.97" pressure="0.74"/>
  </stroke>
  <stroke id="21" atlas="0" sx="1818" sy="229" w="45" h="54" x="275" y="110" layer="0" colour="#884526" size="16.24">
    <point x="285.5" y="153.5" pressure="0.77"/>
    <point x="289.23" y="146.29" pressure="0.89"/>
    <point x="293.46" y="139.36" pressure="0.97"/>
    <point x="299.0" y="133.42" pressure="1.0"/>
    <point x="305.0" y="127.95" pressure="0.97"/>
    <point x="311.72" y="123.39" pressure="0.89"/>
    <point x="319.24" y="120.31" pressure="0.77"/>
  </stroke>
  <stroke id="22" atlas="0" sx="930" sy="0" w="22" h="101" x="298" y="133" layer="0" colour="#A1572B" size="16.24">
    <point x="310.5" y="223.5" pressure="0.74"/>
    <point x="308.98" y="215.52" pressure="0.82"/>
    <point x="309.94" y="207.46" pressure="0.9"/>
    <point x="312.25" y="199.68" pressure="0.95"/>
    <point x="312.89" y="191.58" pressure="0.99"/>
    <point x="315.18" y="183.79" pressure="1.0"/>
    <point x="315.08" y="175.67" pressure="0.99"/>
    <point x="315.67" y="167.57" pressure="0.95"/>
    <point x="317.0" y="159.56" pressure="0.9"/>
    <point x="317.54" y="151.46" pressure="0.82"/>
    <point x="318.5" y="143.4" pressure="0.74"/>
  </stroke>
  <stroke id="23" atlas="0" sx="215" sy="0" w="94" h="113" x="171" y="20" layer="0" colour="#EDCCAF" size="16.24">
    <point x="181.5" y="30.5" pressure="0.73"/>
    <point x="188.66" y="34.33" pressure="0.79"/>
    <point x="195.71" y="38.36" pressure="0.84"/>
    <point x="202.57" y="42.71" pressure="0.89"/>
    <point x="209.08" y="47.56" pressure="0.93"/>
    <point x="215.03" y="53.08" pressure="0.96"/>
    <point x="221.28" y="58.27" pressure="0.99"/>
    <point x="226.73" y="64.28" pressure="1.0"/>
    <point x="230.72" y="71.36" pressure="1.0"/>
    <point x="232.31" y="79.32" pressure="0.99"/>
    <point x="235.73" y="86.68" pressure="0.96"/>
    <point x="239.11" y="94.07" pressure="0.93"/>
    <point x="242.95" y="101.23" pressure="0.89"/>
    <point x="247.0" y="108.26" pressure="0.84"/>
    <point x="250.51" y="115.58" pressure="0.79"/>
    <point x="254.01" y="122.91" pressure="0.73"/>
  </stroke>
  <stroke id="24" atlas="0" sx="64" sy="139" w="60" h="88" x="251" y="59" layer="0" colour="#DB854D" size="16.24">
    <point x="300.5" y="69.5" pressure="0.74"/>
    <point x="300.35" y="77.62" pressure="0.82"/>
    <point x="298.57" y="85.54" pressure="0.9"/>
    <point x="295.1" y="92.88" pressure="0.95"/>
    <point x="293.79" y="100.9" pressure="0.99"/>
    <point x="290.12" y="108.14" pressure="1.0"/>
    <point x="284.56" y="114.06" pressure="0.99"/>
    <point x="277.91" y="118.72" pressure="0.95"/>
    <point x="272.17" y="124.46" pressure="0.9"/>
    <point x="266.31" y="130.09" pressure="0.82"/>
    <point x="261.51" y="136.63" pressure="0.74"/>
  </stroke>
  <stroke id="25" atlas="0" sx="1144" sy="0" w="35" h="97" x="13" y="34" layer="0" colour="#932810" size="16.24">
    <point x="37.5" y="120.5" pressure="0.74"/>
    <point x="33.05" y="113.71" pressure="0.82"/>
    <point x="29.75" y="106.29" pressure="0.9"/>
    <point x="27.52" y="98.48" pressure="0.95"/>
    <point x="26.55" y="90.42" pressure="0.99"/>
    <point x="25.14" y="82.42" pressure="1.0"/>
    <point x="25.91" y="74.34" pressure="0.99"/>
    <point x="26.62" y="66.25" pressure="0.95"/>
    <point x="29.39" y="58.62" pressure="0.9"/>
    <point x="34.05" y="51.97" pressure="0.82"/>
    <point x="37.06" y="44.43" pressure="0.74"/>
  </stroke>
  <stroke id="26" atlas="0" sx="823" sy="391" w="18" h="29" x="0" y="143" layer="0" colour="#AE7045" size="16.24">
    <point x="6.5" y="154.5" pressure="0.91"/>
    <point x="1.52" y="160.91" pressure="0.91"/>
  </stroke>
  <stroke id="27" atlas="0" sx="776" sy="350" w="147" h="36" x="49" y="204" layer="0" colour="#992C13" size="16.24">
    <point x="185.5" y="221.5" pressure="0.73"/>
    <point x="177.51" y="222.94" pressure="0.78"/>
    <point x="169.54" y="224.52" pressure="0.83"/>
    <point x="161.6" y="226.21" pressure="0.88"/>
    <point x="153.73" y="228.2" pressure="0.92"/>
    <point x="145.75" y="229.73" pressure="0.96"/>
    <point x="137.7" y="230.75" pressure="0.98"/>
    <point x="129.6" y="231.27" pressure="0.99"/>
    <point x="121.48" y="231.33" pressure="1.0"/>
    <point x="113.38" y="230.71" pressure="0.99"/>
    <point x="105.36" y="229.43" pressure="0.98"/>
    <point x="97.38" y="227.91" pressure="0.96"/>
    <point x="89.46" y="226.13" pressure="0.92"/>
    <point x="81.61" y="224.07" pressure="0.88"/>
    <point x="73.93" y="221.42" pressure="0.83"/>
    <point x="66.26" y="218.77" pressure="0.78"/>
    <point x="59.57" y="214.17" pressure="0.73"/>
  </stroke>
  <stroke id="28" atlas="0" sx="1025" sy="0" w="37" h="98" x="265" y="46" layer="0" colour="#BD6D3D" size="16.24">
    <point x="284.5" y="133.5" pressure="0.74"/>
    <point x="288.04" y="126.19" pressure="0.82"/>
    <point x="289.94" y="118.3" pressure="0.9"/>
    <point x="290.25" y="110.18" pressure="0.95"/>
    <point x="288.4" y="102.28" pressure="0.99"/>
    <point x="284.32" y="95.26" pressure="1.0"/>
    <point x="280.53" y="88.07" pressure="0.99"/>
    <point x="277.47" y="80.55" pressure="0.95"/>
    <point x="276.21" y="72.53" pressure="0.9"/>
    <point x="277.52" y="64.52" pressure="0.82"/>
    <point x="279.81" y="56.73" pressure="0.74"/>
  </stroke>
  <stroke id="29" atlas="0" sx="1473" sy="0" w="52" h="92" x="26" y="96" layer="0" colour="#C53213" size="16.24">
    <point x="67.5" y="106.5" pressure="0.74"/>
    <point x="61.61" y="112.09" pressure="0.82"/>
    <point x="56.01" y="117.97" pressure="0.9"/>
    <point x="50.63" y="124.05" pressure="0.95"/>
    <point x="45.43" y="130.29" pressure="0.99"/>
    <point x="41.72" y="137.51" pressure="1.0"/>
    <point x="39.22" y="145.24" pressure="0.99"/>
    <point x="37.68" y="153.21" pressure="0.95"/>
    <point x="37.45" y="161.33" pressure="0.9"/>
    <point x="38.61" y="169.36" pressure="0.82"/>
    <point x="40.8" y="177.18" pressure="0.74"/>
  </stroke>
  <stroke id="30" atlas="0" sx="1752" sy="139" w="98" h="70" x="19" y="0" layer="0" colour="#954D24" size="16.24">
    <point x="29.5" y="59.5" pressure="0.74"/>
    <point x="37.45" y="57.83" pressure="0.81"/>
    <point x="45.14" y="55.22" pressure="0.87"/>
    <point x="52.81" y="52.58" pressure="0.92"/>
    <point x="60.56" y="50.13" pressure="0.97"/>
    <point x="67.75" y="46.37" pressure="0.99"/>
    <point x="74.55" y="41.93" pressure="1.0"/>
    <point x="79.61" y="35.58" pressure="0.99"/>
    <point x="84.14" y="28.84" pressure="0.97"/>
    <point x="88.83" y="22.21" pressure="0.92"/>
    <point x="94.28" y="16.19" pressure="0.87"/>
    <point x="100.01" y="10.44" pressure="0.81"/>
    <point x="106.08" y="5.04" pressure="0.74"/>
  </stroke>
  <stroke id="31" atlas="0" sx="1359" sy="229" w="138" h="55" x="57" y="52" layer="0" colour="#D28637" size="16.24">
    <point x="184.5" y="96.5" pressure="0.73"/>
    <point x="177.23" y="92.88" pressure="0.78"/>
    <point x="169.45" y="90.54" pressure="0.83"/>
    <point x="161.68" y="88.21" pressure="0.88"/>
    <point x="153.77" y="86.35" pressure="0.92"/>
    <point x="145.78" y="84.93" pressure="0.96"/>
    <point x="137.7" y="84.07" pressure="0.98"/>
    <point x="129.59" y="84.0" pressure="0.99"/>
    <point x="121.49" y="84.68" pressure="1.0"/>
    <point x="113.5" y="86.11" pressure="0.99"/>
    <point x="105.58" y="87.9" pressure="0.98"/>
    <point x="97.46" y="87.63" pressure="0.96"/>
    <point x="89.85" y="84.81" pressure="0.92"/>
    <point x="82.89" y="80.63" pressure="0.88"/>
    <point x="76.62" y="75.47" pressure="0.83"/>
    <point x="71.46" y="69.2" pressure="0.78"/>
    <point x="67.41" y="62.16" pressure="0.73"/>
  </stroke>
  <stroke id="32" atlas="0" sx="391" sy="139" w="59" h="85" x="169" y="50" layer="0" colour="#D5874A" size="16.24">
    <point x="179.5" y="60.5" pressure="0.74"/>
    <point x="186.51" y="64.6" pressure="0.82"/>
    <point x="193.37" y="68.94" pressure="0.9"/>
    <point x="199.95" y="73.7" pressure="0.95"/>
    <point x="206.1" y="79.01" pressure="0.99"/>
    <point x="211.19" y="85.33" pressure="1.0"/>
    <point x="214.79" y="92.61" pressure="0.99"/>
    <point x="216.6" y="100.53" pressure="0.95"/>
    <point x="216.8" y="108.64" pressure="0.9"/>
    <point x="215.46" y="116.65" pressure="0.82"/>
    <point x="215.91" y="124.76" pressure="0.74"/>
  </stroke>
  <stroke id="33" atlas="0" sx="1428" sy="0" w="44" h="94" x="67" y="137" layer="0" colour="#250503" size="16.24">
    <point x="100.5" y="147.5" pressure="0.74"/>
    <point x="95.68" y="154.04" pressure="0.82"/>
    <point x="90.62" y="160.39" pressure="0.9"/>
    <point x="85.68" y="166.83" pressure="0.95"/>
    <point x="81.86" y="173.99" pressure="0.99"/>
    <point x="79.36" y="181.72" pressure="1.0"/>
    <point x="78.22" y="189.76" pressure="0.99"/>
    <point x="78.57" y="197.87" pressure="0.95"/>
    <point x="80.52" y="205.75" pressure="0.9"/>
    <point x="83.83" y="213.17" pressure="0.82"/>
    <point x="88.17" y="220.04" pressure="0.74"/>
  </stroke>
  <stroke id="34" atlas="0" sx="302" sy="350" w="99" h="39" x="104" y="66" layer="0" colour="#D37E30" size="16.24">
    <point x="192.5" y="94.5" pressure="0.74"/>
    <point x="185.1" y="91.16" pressure="0.82"/>
    <point x="178.04" y="87.15" pressure="0.9"/>
    <point x="170.67" y="83.73" pressure="0.95"/>
    <point x="162.96" y="81.2" pressure="0.99"/>
    <point x="155.07" y="79.26" pressure="1.0"/>
    <point x="147.07" y="77.91" pressure="0.99"/>
    <point x="138.99" y="77.09" pressure="0.95"/>
    <point x="130.87" y="77.04" pressure="0.9"/>
    <point x="122.78" y="77.82" pressure="0.82"/>
    <point x="114.78" y="79.19" pressure="0.74"/>
  </stroke>
  <stroke id="35" atlas="0" sx="130" sy="297" w="124" h="51" x="21" y="189" layer="0" colour="#2A0302" size="16.24">
    <point x="134.5" y="199.5" pressure="0.73"/>
    <point x="126.86" y="202.26" pressure="0.79"/>
    <point x="118.94" y="204.01" pressure="0.84"/>
    <point x="111.92" y="208.11" pressure="0.89"/>
    <point x="105.91" y="213.57" pressure="0.93"/>
    <point x="101.46" y="220.36" pressure="0.96"/>
    <point x="97.03" y="227.16" pressure="0.99"/>
    <point x="90.85" y="232.43" pressure="1.0"/>
    <point x="83.55" y="235.98" pressure="1.0"/>
    <point x="75.53" y="237.28" pressure="0.99"/>
    <point x="67.47" y="236.31" pressure="0.96"/>
    <point x="59.76" y="233.76" pressure="0.93"/>
    <point x="52.42" y="230.28" pressure="0.89"/>
    <point x="45.34" y="226.31" pressure="0.84"/>
    <point x="38.34" y="222.2" pressure="0.79"/>
    <point x="31.26" y="218.23" pressure="0.73"/>
  </stroke>
  <stroke id="36" atlas="0" sx="43" sy="424" w="12" h="23" x="0" y="160" layer="0" colour="#AA6C45" size="16.24">
    <point x="0.5" y="171.5" pressure="1.0"/>
  </stroke>
  <stroke id="37" atlas="0" sx="1874" sy="391" w="26" h="23" x="277" y="217" layer="0" colour="#A5592C" size="16.24">
    <point x="291.5" y="228.5" pressure="0.91"/>
    <point x="288.37" y="235.99" pressure="0.91"/>
  </stroke>
  <stroke id="38" atlas="0" sx="842" sy="391" w="18" h="29" x="0" y="86" layer="0" colour="#BF7341" size="16.24">
    <point x="6.5" y="103.5" pressure="0.91"/>
    <point x="1.79" y="96.88" pressure="0.91"/>
  </stroke>
  <stroke id="39" atlas="0" sx="1600" sy="391" w="34" h="24" x="199" y="216" layer="0" colour="#000000" size="16.24">
    <point x="221.5" y="227.5" pressure="0.85"/>
    <point x="215.88" y="233.36" pressure="1.0"/>
    <point x="210.29" y="239.25" pressure="0.85"/>
  </stroke>
  <stroke id="40" atlas="0" sx="721" sy="350" w="30" h="37" x="0" y="184" layer="0" colour="#D49B6E" size="16.24">
    <point x="19.5" y="194.5" pressure="0.81"/>
    <point x="13.35" y="199.8" pressure="0.98"/>
    <point x="7.19" y="205.09" pressure="0.98"/>
    <point x="1.13" y="210.5" pressure="0.81"/>
  </stroke>
  <stroke id="41" atlas="0" sx="988" sy="297" w="68" h="45" x="52" y="195" layer="0" colour="#5F2116" size="16.24">
    <point x="62.5" y="205.5" pressure="0.76"/>
    <point x="68.77" y="210.66" pressure="0.87"/>
    <point x="75.16" y="215.67" pressure="0.95"/>
    <point x="81.7" y="220.48" pressure="0.99"/>
    <point x="88.34" y="225.15" pressure="0.99"/>
    <point x="95.24" y="229.43" pressure="0.95"/>
    <point x="102.32" y="233.42" pressure="0.87"/>
    <point x="109.47" y="237.26" pressure="0.76"/>
  </stroke>
  <stroke id="42" atlas="0" sx="1460" sy="350" w="100" h="35" x="109" y="33" layer="0" colour="#D99A61" size="16.24">
    <point x="119.5" y="43.5" pressure="0.74"/>
    <point x="127.59" y="44.18" pressure="0.82"/>
    <point x="135.7" y="44.55" pressure="0.9"/>
    <point x="143.82" y="44.85" pressure="0.95"/>
    <point x="151.93" y="45.27" pressure="0.99"/>
    <point x="160.02" y="45.92" pressure="1.0"/>
    <point x="168.06" y="47.09" pressure="0.99"/>
    <point x="175.99" y="48.83" pressure="0.95"/>
    <point x="183.77" y="51.13" pressure="0.9"/>
    <point x="191.38" y="53.98" pressure="0.82"/>
    <point x="198.78" y="57.32" pressure="0.74"/>
  </stroke>
  <stroke id="43" atlas="0" sx="923" sy="391" w="22" h="28" x="298" y="71" layer="0" colour="#C48456" size="16.24">
    <point x="309.5" y="87.5" pressure="0.91"/>
    <point x="315.89" y="82.49" pressure="0.91"/>
  </stroke>
  <stroke id="44" atlas="0" sx="1596" sy="229" w="87" h="55" x="187" y="185" layer="0" colour="#220A02" size="16.24">
    <point x="197.5" y="238.5" pressure="0.74"/>
    <point x="204.94" y="235.24" pressure="0.82"/>
    <point x="212.99" y="234.2" pressure="0.9"/>
    <point x="220.74" y="231.79" pressure="0.95"/>
    <point x="228.16" y="228.49" pressure="0.99"/>
    <point x="235.23" y="224.49" pressure="1.0"/>
    <point x="241.74" y="219.64" pressure="0.99"/>
    <point x="247.83" y="214.26" pressure="0.95"/>
    <point x="253.54" y="208.49" pressure="0.9"/>
    <point x="258.64" y="202.17" pressure="0.82"/>
    <point x="263.19" y="195.45" pressure="0.74"/>
  </stroke>
  <stroke id="45" atlas="0" sx="0" sy="229" w="135" h="67" x="29" y="161" layer="0" colour="#360702" size="16.24">
    <point x="153.5" y="214.5" pressure="0.73"/>
    <point x="145.38" y="214.78" pressure="0.78"/>
    <point x="137.27" y="214.87" pressure="0.83"/>
    <point x="129.15" y="214.97" pressure="0.88"/>
    <point x="121.04" y="215.5" pressure="0.92"/>
    <point x="112.98" y="216.48" pressure="0.96"/>
    <point x="104.87" y="216.73" pressure="0.98"/>
    <point x="96.97" y="214.84" pressure="0.99"/>
    <point x="89.71" y="211.21" pressure="1.0"/>
    <point x="82.59" y="207.3" pressure="0.99"/>
    <point x="75.51" y="203.33" pressure="0.98"/>
    <point x="68.64" y="199.0" pressure="0.96"/>
    <point x="61.88" y="194.49" pressure="0.92"/>
    <point x="55.64" y="189.3" pressure="0.88"/>
    <point x="49.78" y="183.68" pressure="0.83"/>
    <point x="44.36" y="177.63" pressure="0.78"/>
    <point x="39.3" y="171.28" pressure="0.73"/>
  </stroke>
  <stroke id="46" atlas="0" sx="1969" sy="391" w="18" h="23" x="0" y="113" layer="0" colour="#C67C49" size="16.24">
    <point x="6.5" y="124.5" pressure="1.0"/>
  </stroke>
  <stroke id="47" atlas="0" sx="1807" sy="0" w="64" h="90" x="242" y="13" layer="0" colour="#9D6743" size="16.24">
    <point x="295.5" y="23.5" pressure="0.74"/>
    <point x="290.82" y="30.13" pressure="0.82"/>
    <point x="288.2" y="37.82" pressure="0.9"/>
    <point x="283.29" y="44.29" pressure="0.95"/>
    <point x="278.51" y="50.85" pressure="0.99"/>
    <point x="274.86" y="58.1" pressure="1.0"/>
    <point x="271.63" y="65.55" pressure="0.99"/>
    <point x="267.44" y="72.51" pressure="0.95"/>
    <point x="262.42" y="78.89" pressure="0.9"/>
    <point x="258.32" y="85.9" pressure="0.82"/>
    <point x="252.94" y="91.98" pressure="0.74"/>
  </stroke>
  <stroke id="48" atlas="0" sx="1926" sy="229" w="40" h="53" x="0" y="87" layer="0" colour="#BB4E2B" size="16.24">
    <point x="29.5" y="129.5" pressure="0.78"/>
    <point x="24.07" y="123.46" pressure="0.91"/>
    <point x="19.65" y="116.65" pressure="0.99"/>
    <point x="15.12" y="109.92" pressure="0.99"/>
    <point x="8.84" y="104.76" pressure="0.91"/>
    <point x="4.25" y="98.06" pressure="0.78"/>
  </stroke>
  <stroke id="49" atlas="0" sx="715" sy="0" w="48" h="103" x="53" y="101" layer="0" colour="#5C0D04" size="16.24">
    <point x="90.5" y="193.5" pressure="0.74"/>
    <point x="84.96" y="187.57" pressure="0.81"/>
    <point x="79.69" y="181.39" pressure="0.87"/>
    <point x="74.91" y="174.82" pressure="0.92"/>
    <point x="70.7" y="167.88" pressure="0.97"/>
    <point x="67.15" y="160.58" pressure="0.99"/>
    <point x="64.7" y="152.84" pressure="1.0"/>
    <point x="64.18" y="144.73" pressure="0.99"/>
    <point x="65.3" y="136.69" pressure="0.97"/>
    <point x="67.72" y="128.94" pressure="0.92"/>
    <point x="71.26" y="121.63" pressure="0.87"/>
    <point x="76.85" y="115.74" pressure="0.81"/>
    <point x="83.77" y="111.48" pressure="0.74"/>
  </stroke>
  <stroke id="50" atlas="0" sx="1166" sy="391" w="39" h="26" x="281" y="1" layer="0" colour="#AB6C43" size="16.24">
    <point x="291.5" y="13.5" pressure="0.81"/>
    <point x="299.6" y="12.88" pressure="0.98"/>
    <point x="307.7" y="13.37" pressure="0.98"/>
    <point x="315.25" y="16.36" pressure="0.81"/>
  </stroke>
  <stroke id="51" atlas="0" sx="290" sy="229" w="50" h="66" x="0" y="0" layer="0" colour="#422B1A" size="16.24">
    <point x="39.5" y="10.5" pressure="0.76"/>
    <point x="36.54" y="18.06" pressure="0.87"/>
    <point x="32.8" y="25.27" pressure="0.95"/>
    <point x="28.34" y="32.05" pressure="0.99"/>
    <point x="23.29" y="38.41" pressure="0.99"/>
    <point x="17.74" y="44.34" pressure="0.95"/>
    <point x="11.91" y="49.99" pressure="0.87"/>
    <point x="5.81" y="55.35" pressure="0.76"/>
  </stroke>
  <stroke id="52" atlas="0" sx="16" sy="424" w="13" h="23" x="0" y="25" layer="0" colour="#030201" size="16.24">
    <point x="1.5" y="36.5" pressure="1.0"/>
  </stroke>
  <stroke id="53" atlas="0" sx="511" sy="139" w="113" h="83" x="175" y="127" layer="0" colour="#7A5D48" size="16.24">
    <point x="185.5" y="186.5" pressure="0.73"/>
    <point x="192.35" y="190.86" pressure="0.78"/>
    <point x="200.14" y="193.14" pressure="0.83"/>
    <point x="208.19" y="194.2" pressure="0.88"/>
    <point x="215.65" y="197.41" pressure="0.92"/>
    <point x="223.73" y="198.3" pressure="0.96"/>
    <point x="231.77" y="197.18" pressure="0.98"/>
    <point x="239.32" y="194.19" pressure="0.99"/>
    <point x="246.54" y="190.48" pressure="1.0"/>
    <point x="253.45" y="186.21" pressure="0.99"/>
    <point x="260.22" y="181.73" pressure="0.98"/>
    <point x="265.65" y="175.7" pressure="0.96"/>
    <point x="269.91" y="168.78" pressure="0.92"/>
    <point x="272.56" y="161.11" pressure="0.88"/>
    <point x="274.99" y="153.36" pressure="0.83"/>
    <point x="275.18" y="145.24" pressure="0.78"/>
    <point x="277.75" y="137.54" pressure="0.73"/>
  </stroke>
  <stroke id="54" atlas="0" sx="451" sy="139" w="59" h="85" x="93" y="155" layer="0" colour="#330503" size="16.24">
    <point x="141.5" y="165.5" pressure="0.74"/>
    <point x="136.32" y="171.76" pressure="0.82"/>
    <point x="133.06" y="179.19" pressure="0.9"/>
    <point x="131.19" y="187.09" pressure="0.95"/>
    <point x="127.71" y="194.43" pressure="0.99"/>
    <point x="122.61" y="200.75" pressure="1.0"/>
    <point x="118.9" y="207.97" pressure="0.99"/>
    <point x="117.46" y="215.96" pressure="0.95"/>
    <point x="113.95" y="223.29" pressure="0.9"/>
    <point x="109.47" y="230.06" pressure="0.82"/>
    <point x="103.27" y="235.31" pressure="0.74"/>
  </stroke>
  <stroke id="55" atlas="0" sx="136" sy="229" w="85" h="67" x="203" y="156" layer="0" colour="#96270F" size="16.24">
    <point x="213.5" y="212.5" pressure="0.74"/>
    <point x="221.11" y="209.68" pressure="0.82"/>
    <point x="228.66" y="206.67" pressure="0.9"/>
    <point x="236.01" y="203.23" pressure="0.95"/>
    <point x="243.08" y="199.24" pressure="0.99"/>
    <point x="250.01" y="195.01" pressure="1.0"/>
    <point x="257.36" y="191.54" pressure="0.99"/>
    <point x="263.66" y="186.42" pressure="0.95"/>
    <point x="269.15" y="180.44" pressure="0.9"/>
    <point x="274.08" y="173.99" pressure="0.82"/>
    <point x="277.07" y="166.44" pressure="0.74"/>
  </stroke>
  <stroke id="56" atlas="0" sx="606" sy="297" w="93" h="47" x="227" y="139" layer="0" colour="#C93714" size="16.24">
    <point x="237.5" y="172.5" pressure="0.74"/>
    <point x="245.4" y="174.4" pressure="0.81"/>
    <point x="253.51" y="174.27" pressure="0.88"/>
    <point x="261.36" y="172.16" pressure="0.94"/>
    <point x="268.99" y="169.4" pressure="0.98"/>
    <point x="277.11" y="169.17" pressure="1.0"/>
    <point x="285.03" y="167.37" pressure="1.0"/>
    <point x="292.99" y="165.78" pressure="0.98"/>
    <point x="300.86" y="163.77" pressure="0.94"/>
    <point x="308.45" y="160.9" pressure="0.88"/>
    <point x="314.92" y="155.99" pressure="0.81"/>
    <point x="320.0" y="149.65" pressure="0.74"/>
  </stroke>
  <stroke id="57" atlas="0" sx="1063" sy="0" w="34" h="98" x="186" y="92" layer="0" colour="#855F4D" size="16.24">
    <point x="198.5" y="179.5" pressure="0.74"/>
    <point x="203.29" y="172.94" pressure="0.82"/>
    <point x="206.38" y="165.44" pressure="0.9"/>
    <point x="207.76" y="157.43" pressure="0.95"/>
    <point x="207.68" y="149.31" pressure="0.99"/>
    <point x="205.14" y="141.6" pressure="1.0"/>
    <point x="203.29" y="133.69" pressure="0.99"/>
    <point x="199.39" y="126.57" pressure="0.95"/>
    <point x="197.17" y="118.76" pressure="0.9"/>
    <point x="197.43" y="110.65" pressure="0.82"/>
    <point x="199.56" y="102.81" pressure="0.74"/>
  </stroke>
  <stroke id="58" atlas="0" sx="736" sy="139" w="60" h="81" x="152" y="100" layer="0" colour="#776353" size="16.24">
    <point x="195.5" y="170.5" pressure="0.74"/>
    <point x="198.34" y="162.89" pressure="0.82"/>
    <point x="200.01" y="154.95" pressure="0.9"/>
    <point x="200.14" y="146.83" pressure="0.95"/>
    <point x="198.98" y="138.79" pressure="0.99"/>
    <point x="195.35" y="131.53" pressure="1.0"/>
    <point x="190.11" y="125.33" pressure="0.99"/>
    <point x="184.7" y="119.27" pressure="0.95"/>
    <point x="177.9" y="114.84" pressure="0.9"/>
    <point x="170.3" y="111.96" pressure="0.82"/>
    <point x="162.39" y="110.15" pressure="0.74"/>
  </stroke>
  <stroke id="59" atlas="0" sx="485" sy="350" w="100" h="37" x="127" y="2" layer="0" colour="#D16F34" size="16.24">
    <point x="216.5" y="27.5" pressure="0.74"/>
    <point x="208.42" y="28.34" pressure="0.82"/>
    <point x="200.34" y="27.58" pressure="0.9"/>
    <point x="192.42" y="25.77" pressure="0.95"/>
    <point x="184.67" y="23.34" pressure="0.99"/>
    <point x="176.98" y="20.74" pressure="1.0"/>
    <point x="169.23" y="18.32" pressure="0.99"/>
    <point x="161.35" y="16.36" pressure="0.95"/>
    <point x="153.4" y="14.73" pressure="0.9"/>
    <point x="145.37" y="13.51" pressure="0.82"/>
    <point x="137.28" y="12.76" pressure="0.74"/>
  </stroke>
  <stroke id="60" atlas="0" sx="0" sy="350" w="95" h="40" x="215" y="186" layer="0" colour="#AD5829" size="16.24">
    <point x="299.5" y="212.5" pressure="0.74"/>
    <point x="292.14" y="209.07" pressure="0.82"/>
    <point x="284.67" y="205.88" pressure="0.9"/>
    <point x="277.8" y="201.56" pressure="0.95"/>
    <point x="270.21" y="198.68" pressure="0.99"/>
    <point x="262.1" y="198.19" pressure="1.0"/>
    <point x="254.21" y="200.08" pressure="0.99"/>
    <point x="246.91" y="203.65" pressure="0.95"/>
    <point x="240.72" y="208.9" pressure="0.9"/>
    <point x="233.27" y="212.13" pressure="0.82"/>
    <point x="225.97" y="215.69" pressure="0.74"/>
  </stroke>
  <stroke id="61" atlas="0" sx="808" sy="0" w="26" h="102" x="213" y="92" layer="0" colour="#C13011" size="16.24">
    <point x="227.5" y="102.5" pressure="0.74"/>
    <point x="227.38" y="110.62" pressure="0.82"/>
    <point x="227.05" y="118.73" pressure="0.9"/>
    <point x="226.16" y="126.8" pressure="0.95"/>
    <point x="224.88" y="134.82" pressure="0.99"/>
    <point x="224.4" y="142.93" pressure="1.0"/>
    <point x="224.7" y="151.04" pressure="0.99"/>
    <point x="225.8" y="159.09" pressure="0.95"/>
    <point x="226.69" y="167.16" pressure="0.9"/>
    <point x="227.31" y="175.26" pressure="0.82"/>
    <point x="228.09" y="183.34" pressure="0.74"/>
  </stroke>
  <stroke id="62" atlas="0" sx="68" sy="0" w="52" h="135" x="7" y="78" layer="0" colour="#3A0F07" size="16.24">
    <point x="48.5" y="202.5" pressure="0.73"/>
    <point x="44.64" y="195.35" pressure="0.79"/>
    <point x="41.05" y="188.07" pressure="0.84"/>
    <point x="35.89" y="181.81" pressure="0.89"/>
    <point x="31.42" y="175.03" pressure="0.93"/>
    <point x="27.8" y="167.76" pressure="0.96"/>
    <point x="24.79" y="160.21" pressure="0.99"/>
    <point x="22.44" y="152.44" pressure="1.0"/>
    <point x="20.63" y="144.53" pressure="1.0"/>
    <point x="19.79" y="136.45" pressure="0.99"/>
    <point x="20.1" y="128.34" pressure="0.96"/>
    <point x="20.4" y="120.22" pressure="0.93"/>
    <point x="19.97" y="112.11" pressure="0.89"/>
    <point x="17.93" y="104.25" pressure="0.84"/>
    <point x="18.29" y="96.14" pressure="0.79"/>
    <point x="17.21" y="88.1" pressure="0.73"/>
  </stroke>
  <stroke id="63" atlas="0" sx="1373" sy="424" w="23" h="14" x="231" y="226" layer="0" colour="#9A562F" size="16.24">
    <point x="242.5" y="237.5" pressure="1.0"/>
  </stroke>
  <stroke id="64" atlas="0" sx="1098" sy="0" w="45" h="97" x="96" y="87" layer="0" colour="#3C0C07" size="16.24">
    <point x="130.5" y="173.5" pressure="0.74"/>
    <point x="124.95" y="167.57" pressure="0.82"/>
    <point x="121.22" y="160.36" pressure="0.9"/>
    <point x="119.56" y="152.41" pressure="0.95"/>
    <point x="117.42" y="144.58" pressure="0.99"/>
    <point x="113.34" y="137.56" pressure="1.0"/>
    <point x="111.1" y="129.75" pressure="0.99"/>
    <point x="111.24" y="121.63" pressure="0.95"/>
    <point x="111.6" y="113.52" pressure="0.9"/>
    <point x="109.96" y="105.57" pressure="0.82"/>
    <point x="106.99" y="98.01" pressure="0.74"/>
  </stroke>
  <stroke id="65" atlas="0" sx="1673" sy="139" w="78" h="71" x="71" y="113" layer="0" colour="#1E0402" size="16.24">
    <point x="138.5" y="173.5" pressure="0.74"/>
    <point x="132.76" y="167.76" pressure="0.82"/>
    <point x="127.04" y="161.99" pressure="0.9"/>
    <point x="123.11" y="154.89" pressure="0.95"/>
    <point x="120.44" y="147.22" pressure="0.99"/>
    <point x="116.49" y="140.13" pressure="1.0"/>
    <point x="111.37" y="133.83" pressure="0.99"/>
    <point x="104.75" y="129.12" pressure="0.95"/>
    <point x="97.22" y="126.07" pressure="0.9"/>
    <point x="89.29" y="124.33" pressure="0.82"/>
    <point x="81.18" y="124.07" pressure="0.74"/>
  </stroke>
  <stroke id="66" atlas="0" sx="1949" sy="391" w="19" h="23" x="0" y="103" layer="0" colour="#A7653B" size="16.24">
    <point x="7.5" y="114.5" pressure="1.0"/>
  </stroke>
  <stroke id="67" atlas="0" sx="1498" sy="229" w="97" h="55" x="127" y="115" layer="0" colour="#3D190D" size="16.24">
    <point x="213.5" y="159.5" pressure="0.74"/>
    <point x="209.95" y="152.2" pressure="0.81"/>
    <point x="204.67" y="146.03" pressure="0.88"/>
    <point x="198.89" y="140.32" pressure="0.94"/>
    <point x="193.16" y="134.57" pressure="0.98"/>
    <point x="186.23" y="130.33" pressure="1.0"/>
    <point x="178.37" y="128.31" pressure="1.0"/>
    <point x="170.34" y="127.08" pressure="0.98"/>
    <point x="162.25" y="126.46" pressure="0.94"/>
    <point x="154.13" y="126.11" pressure="0.88"/>
    <point x="146.02" y="125.78" pressure="0.81"/>
    <point x="137.91" y="125.29" pressure="0.74"/>
  </stroke>
  <stroke id="68" atlas="0" sx="969" sy="424" w="62" h="16" x="258" y="224" layer="0" colour="#98542B" size="16.24">
    <point x="268.5" y="238.5" pressure="0.77"/>
    <point x="276.32" y="236.32" pressure="0.89"/>
    <point x="284.44" y="236.39" pressure="0.97"/>
    <point x="292.53" y="237.14" pressure="1.0"/>
    <point x="300.54" y="235.85" pressure="0.97"/>
    <point x="308.65" y="236.27" pressure="0.89"/>
    <point x="316.58" y="234.51" pressure="0.77"/>
  </stroke>
  <stroke id="69" atlas="0" sx="0" sy="297" w="110" h="52" x="122" y="33" layer="0" colour="#BE8655" size="16.24">
    <point x="132.5" y="43.5" pressure="0.74"/>
    <point x="140.62" y="43.72" pressure="0.81"/>
    <point x="148.73" y="44.08" pressure="0.87"/>
    <point x="156.83" y="44.66" pressure="0.92"/>
    <point x="164.89" y="45.62" pressure="0.97"/>
    <point x="172.87" y="47.14" pressure="0.99"/>
    <point x="180.72" y="49.22" pressure="1.0"/>
    <point x="188.39" y="51.86" pressure="0.99"/>
    <point x="195.88" y="55.01" pressure="0.97"/>
    <point x="203.16" y="58.6" pressure="0.92"/>
    <point x="210.09" y="62.83" pressure="0.87"/>
    <point x="216.18" y="68.21" pressure="0.81"/>
    <point x="221.36" y="74.46" pressure="0.74"/>
  </stroke>
  <stroke id="70" atlas="0" sx="986" sy="0" w="38" h="98" x="65" y="92" layer="0" colour="#4B0903" size="16.24">
    <point x="85.5" y="179.5" pressure="0.74"/>
    <point x="82.51" y="171.95" pressure="0.82"/>
    <point x="79.84" y="164.28" pressure="0.9"/>
    <point x="77.8" y="156.42" pressure="0.95"/>
    <point x="76.67" y="148.38" pressure="0.99"/>
    <point x="77.04" y="140.27" pressure="1.0"/>
    <point x="79.22" y="132.45" pressure="0.99"/>
    <point x="82.88" y="125.2" pressure="0.95"/>
    <point x="87.36" y="118.43" pressure="0.9"/>
    <point x="90.46" y="110.92" pressure="0.82"/>
    <point x="92.0" y="102.95" pressure="0.74"/>
  </stroke>
  <stroke id="71" atlas="0" sx="924" sy="350" w="101" h="36" x="74" y="202" layer="0" colour="#620D04" size="16.24">
    <point x="164.5" y="212.5" pressure="0.74"/>
    <point x="156.86" y="215.24" pressure="0.82"/>
    <point x="149.06" y="217.51" pressure="0.9"/>
    <point x="141.11" y="219.17" pressure="0.95"/>
    <point x="133.08" y="220.34" pressure="0.99"/>
    <point x="125.0" y="221.23" pressure="1.0"/>
    <point x="116.95" y="222.27" pressure="0.99"/>
    <point x="109.04" y="224.1" pressure="0.95"/>
    <point x="101.11" y="225.85" pressure="0.9"/>
    <point x="93.05" y="226.79" pressure="0.82"/>
    <point x="84.93" y="226.87" pressure="0.74"/>
  </stroke>
  <stroke id="72" atlas="0" sx="641" sy="229" w="74" h="63" x="246" y="0" layer="0" colour="#C56F39" size="16.24">
    <point x="256.5" y="4.5" pressure="0.74"/>
    <point x="264.62" y="4.46" pressure="0.82"/>
    <point x="272.47" y="6.54" pressure="0.9"/>
    <point x="279.38" y="10.8" pressure="0.95"/>
    <point x="284.75" y="16.89" pressure="0.99"/>
    <point x="291.58" y="21.28" pressure="1.0"/>
    <point x="298.16" y="26.03" pressure="0.99"/>
    <point x="303.07" y="32.5" pressure="0.95"/>
    <point x="307.61" y="39.24" pressure="0.9"/>
    <point x="312.45" y="45.75" pressure="0.82"/>
    <point x="316.5" y="52.79" pressure="0.74"/>
  </stroke>
  <stroke id="73" atlas="0" sx="797" sy="139" w="94" h="80" x="1" y="0" layer="0" colour="#C25F28" size="16.24">
    <point x="84.5" y="6.5" pressure="0.74"/>
    <point x="78.31" y="11.75" pressure="0.81"/>
    <point x="72.53" y="17.45" pressure="0.87"/>
    <point x="67.06" y="23.46" pressure="0.92"/>
    <point x="61.9" y="29.73" pressure="0.97"/>
    <point x="56.06" y="35.37" pressure="0.99"/>
    <point x="48.86" y="39.11" pressure="1.0"/>
    <point x="41.52" y="42.6" pressure="0.99"/>
    <point x="34.47" y="46.62" pressure="0.97"/>
    <point x="27.63" y="51.0" pressure="0.92"/>
    <point x="21.32" y="56.1" pressure="0.87"/>
    <point x="15.85" y="62.11" pressure="0.81"/>
    <point x="11.46" y="68.94" pressure="0.74"/>
  </stroke>
  <stroke id="74" atlas="0" sx="1688" sy="297" w="96" h="42" x="78" y="63" layer="0" colour="#BB6B2F" size="16.24">
    <point x="163.5" y="74.5" pressure="0.74"/>
    <point x="155.39" y="74.09" pressure="0.82"/>
    <point x="147.27" y="73.96" pressure="0.9"/>
    <point x="139.15" y="74.05" pressure="0.95"/>
    <point x="131.05" y="74.66" pressure="0.99"/>
    <point x="123.03" y="75.93" pressure="1.0"/>
    <point x="115.09" y="77.6" pressure="0.99"/>
    <point x="107.04" y="78.69" pressure="0.95"/>
    <point x="99.59" y="81.92" pressure="0.9"/>
    <point x="93.42" y="87.19" pressure="0.82"/>
    <point x="89.09" y="94.06" pressure="0.74"/>
  </stroke>
  <stroke id="75" atlas="0" sx="970" sy="229" w="73" h="59" x="0" y="0" layer="0" colour="#622E16" size="16.24">
    <point x="62.5" y="6.5" pressure="0.75"/>
    <point x="55.74" y="10.99" pressure="0.84"/>
    <point x="49.05" y="15.6" pressure="0.91"/>
    <point x="42.35" y="20.19" pressure="0.97"/>
    <point x="35.74" y="24.91" pressure="1.0"/>
    <point x="29.2" y="29.72" pressure="1.0"/>
    <point x="22.65" y="34.52" pressure="0.97"/>
    <point x="16.07" y="39.28" pressure="0.91"/>
    <point x="9.47" y="44.01" pressure="0.84"/>
    <point x="2.79" y="48.62" pressure="0.75"/>
  </stroke>
  <stroke id="76" atlas="0" sx="1147" sy="424" w="23" h="16" x="83" y="0" layer="0" colour="#C25F29" size="16.24">
    <point x="94.5" y="4.5" pressure="1.0"/>
  </stroke>
  <stroke id="77" atlas="0" sx="901" sy="0" w="28" h="101" x="207" y="101" layer="0" colour="#98240C" size="16.24">
    <point x="224.5" y="111.5" pressure="0.74"/>
    <point x="223.2" y="119.52" pressure="0.82"/>
    <point x="221.54" y="127.46" pressure="0.9"/>
    <point x="219.8" y="135.39" pressure="0.95"/>
    <point x="219.08" y="143.48" pressure="0.99"/>
    <point x="219.46" y="151.59" pressure="1.0"/>
    <point x="221.02" y="159.56" pressure="0.99"/>
    <point x="222.7" y="167.51" pressure="0.95"/>
    <point x="223.83" y="175.55" pressure="0.9"/>
    <point x="224.3" y="183.65" pressure="0.82"/>
    <point x="224.05" y="191.77" pressure="0.74"/>
  </stroke>
  <stroke id="78" atlas="0" sx="1825" sy="297" w="93" h="41" x="136" y="68" layer="0" colour="#E18D34" size="16.24">
    <point x="146.5" y="98.5" pressure="0.74"/>
    <point x="152.04" y="92.56" pressure="0.82"/>
    <point x="158.75" y="87.99" pressure="0.9"/>
    <point x="166.06" y="84.45" pressure="0.95"/>
    <point x="173.77" y="81.91" pressure="0.99"/>
    <point x="181.73" y="80.3" pressure="1.0"/>
    <point x="189.85" y="80.08" pressure="0.99"/>
    <point x="197.94" y="79.41" pressure="0.95"/>
    <point x="205.89" y="81.06" pressure="0.9"/>
    <point x="213.03" y="84.91" pressure="0.82"/>
    <point x="218.88" y="90.55" pressure="0.74"/>
  </stroke>
  <stroke id="79" atlas="0" sx="1690" sy="350" w="26" h="35" x="61" y="0" layer="0" colour="#BC5B28" size="16.24">
    <point x="72.5" y="24.5" pressure="0.81"/>
    <point x="72.31" y="16.38" pressure="0.98"/>
    <point x="73.61" y="8.37" pressure="0.98"/>
    <point x="76.36" y="0.73" pressure="0.81"/>
  </stroke>
  <stroke id="80" atlas="0" sx="822" sy="229" w="56" h="61" x="264" y="0" layer="0" colour="#B5653A" size="16.24">
    <point x="274.5" y="50.5" pressure="0.75"/>
    <point x="282.6" y="49.94" pressure="0.84"/>
    <point x="290.28" y="47.3" pressure="0.91"/>
    <point x="297.69" y="43.97" pressure="0.97"/>
    <point x="304.09" y="38.98" pressure="1.0"/>
    <point x="308.61" y="32.24" pressure="1.0"/>
    <point x="311.3" y="24.58" pressure="0.97"/>
    <point x="313.0" y="16.64" pressure="0.91"/>
    <point x="314.4" y="8.64" pressure="0.84"/>
    <point x="315.18" y="0.56" pressure="0.75"/>
  </stroke>
  <stroke id="81" atlas="0" sx="1684" sy="229" w="86" h="55" x="224" y="77" layer="0" colour="#C37F4F" size="16.24">
    <point x="299.5" y="87.5" pressure="0.74"/>
    <point x="293.8" y="93.28" pressure="0.82"/>
    <point x="290.18" y="100.55" pressure="0.9"/>
    <point x="284.77" y="106.61" pressure="0.95"/>
    <point x="278.37" y="111.61" pressure="0.99"/>
    <point x="271.53" y="115.97" pressure="1.0"/>
    <point x="264.3" y="119.67" pressure="0.99"/>
    <point x="256.28" y="120.95" pressure="0.95"/>
    <point x="248.25" y="119.73" pressure="0.9"/>
    <point x="240.74" y="116.65" pressure="0.82"/>
    <point x="234.24" y="111.78" pressure="0.74"/>
  </stroke>
  <stroke id="82" atlas="0" sx="121" sy="0" w="53" h="118" x="77" y="98" layer="0" colour="#090100" size="16.24">
    <point x="119.5" y="205.5" pressure="0.73"/>
    <point x="115.18" y="198.63" pressure="0.8"/>
    <point x="111.48" y="191.4" pressure="0.86"/>
    <point x="109.23" y="183.59" pressure="0.91"/>
    <point x="104.73" y="176.84" pressure="0.95"/>
    <point x="99.7" y="170.46" pressure="0.98"/>
    <point x="95.28" y="163.65" pressure="1.0"/>
    <point x="92.04" y="156.2" pressure="1.0"/>
    <point x="89.48" y="148.5" pressure="0.98"/>
    <point x="88.14" y="140.49" pressure="0.95"/>
    <point x="88.32" y="132.37" pressure="0.91"/>
    <point x="90.21" y="124.47" pressure="0.86"/>
    <point x="93.53" y="117.07" pressure="0.8"/>
    <point x="94.75" y="109.04" pressure="0.73"/>
  </stroke>
  <stroke id="83" atlas="0" sx="1771" sy="229" w="46" h="55" x="274" y="83" layer="0" colour="#AA6A3E" size="16.24">
    <point x="284.5" y="93.5" pressure="0.77"/>
    <point x="287.41" y="101.08" pressure="0.89"/>
    <point x="292.19" y="107.64" pressure="0.97"/>
    <point x="298.0" y="113.32" pressure="1.0"/>
    <point x="303.3" y="119.47" pressure="0.97"/>
    <point x="310.06" y="123.98" pressure="0.89"/>
    <point x="317.28" y="127.68" pressure="0.77"/>
  </stroke>
  <stroke id="84" atlas="0" sx="716" sy="229" w="105" h="61" x="215" y="179" layer="0" colour="#B85B2B" size="16.24">
    <point x="313.5" y="200.5" pressure="0.73"/>
    <point x="306.17" y="197.01" pressure="0.79"/>
    <point x="298.96" y="193.28" pressure="0.85"/>
    <point x="290.99" y="191.7" pressure="0.9"/>
    <point x="282.91" y="190.95" pressure="0.94"/>
    <point x="274.82" y="191.65" pressure="0.97"/>
    <point x="266.72" y="191.06" pressure="0.99"/>
    <point x="258.84" y="193.04" pressure="1.0"/>
    <point x="251.69" y="196.89" pressure="0.99"/>
    <point x="246.01" y="202.69" pressure="0.97"/>
    <point x="241.98" y="209.74" pressure="0.94"/>
    <point x="238.27" y="216.96" pressure="0.9"/>
    <point x="234.24" y="224.01" pressure="0.85"/>
    <point x="230.11" y="231.0" pressure="0.79"/>
    <point x="225.56" y="237.73" pressure="0.73"/>
  </stroke>
  <stroke id="85" atlas="0" sx="527" sy="297" w="78" h="48" x="0" y="0" layer="0" colour="#25170E" size="16.24">
    <point x="2.5" y="2.5" pressure="0.74"/>
    <point x="7.67" y="8.76" pressure="0.82"/>
    <point x="10.82" y="16.24" pressure="0.9"/>
    <point x="16.01" y="22.49" pressure="0.95"/>
    <point x="20.92" y="28.95" pressure="0.99"/>
    <point x="27.62" y="33.54" pressure="1.0"/>
    <point x="35.31" y="36.15" pressure="0.99"/>
    <point x="43.4" y="36.85" pressure="0.95"/>
    <point x="51.46" y="35.89" pressure="0.9"/>
    <point x="59.53" y="34.95" pressure="0.82"/>
    <point x="67.51" y="36.47" pressure="0.74"/>
  </stroke>
  <stroke id="86" atlas="0" sx="1244" sy="229" w="30" h="57" x="290" y="0" layer="0" colour="#E19966" size="16.24">
    <point x="300.5" y="0.5" pressure="0.77"/>
    <point x="302.5" y="8.37" pressure="0.89"/>
    <point x="306.13" y="15.63" pressure="0.97"/>
    <point x="308.44" y="23.42" pressure="1.0"/>
    <point x="310.44" y="31.29" pressure="0.97"/>
    <point x="313.14" y="38.95" pressure="0.89"/>
    <point x="316.79" y="46.2" pressure="0.77"/>
  </stroke>
  <stroke id="87" atlas="0" sx="781" sy="297" w="43" h="46" x="277" y="109" layer="0" colour="#7F4123" size="16.24">
    <point x="287.5" y="144.5" pressure="0.78"/>
    <point x="292.69" y="138.25" pressure="0.91"/>
    <point x="298.57" y="132.66" pressure="0.99"/>
    <point x="304.8" y="127.45" pressure="0.99"/>
    <point x="311.65" y="123.09" pressure="0.91"/>
    <point x="319.23" y="120.18" pressure="0.78"/>
  </stroke>
  <stroke id="88" atlas="0" sx="426" sy="229" w="90" h="64" x="3" y="22" layer="0" colour="#AD4F23" size="16.24">
    <point x="13.5" y="75.5" pressure="0.74"/>
    <point x="20.07" y="70.72" pressure="0.82"/>
    <point x="26.84" y="66.24" pressure="0.9"/>
    <point x="33.87" y="62.19" pressure="0.95"/>
    <point x="40.73" y="57.84" pressure="0.99"/>
    <point x="47.52" y="53.39" pressure="1.0"/>
    <point x="54.61" y="49.43" pressure="0.99"/>
    <point x="61.62" y="45.33" pressure="0.95"/>
    <point x="68.2" y="40.57" pressure="0.9"/>
    <point x="75.05" y="36.22" pressure="0.82"/>
    <point x="82.29" y="32.52" pressure="0.74"/>
  </stroke>
  <stroke id="89" atlas="0" sx="1372" sy="139" w="73" h="74" x="230" y="0" layer="0" colour="#B7764A" size="16.24">
    <point x="292.5" y="3.5" pressure="0.74"/>
    <point x="289.87" y="11.18" pressure="0.82"/>
    <point x="285.23" y="17.85" pressure="0.9"/>
    <point x="279.8" y="23.89" pressure="0.95"/>
    <point x="273.78" y="29.33" pressure="0.99"/>
    <point x="266.72" y="33.35" pressure="1.0"/>
    <point x="259.93" y="37.8" pressure="0.99"/>
    <point x="254.46" y="43.81" pressure="0.95"/>
    <point x="250.26" y="50.75" pressure="0.9"/>
    <point x="245.9" y="57.6" pressure="0.82"/>
    <point x="240.12" y="63.31" pressure="0.74"/>
  </stroke>
  <stroke id="90" atlas="0" sx="1376" sy="0" w="51" h="94" x="269" y="141" layer="0" colour="#C06735" size="16.24">
    <point x="279.5" y="224.5" pressure="0.74"/>
    <point x="279.67" y="216.38" pressure="0.82"/>
    <point x="280.62" y="208.32" pressure="0.9"/>
    <point x="280.44" y="200.2" pressure="0.95"/>
    <point x="282.8" y="192.43" pressure="0.99"/>
    <point x="286.47" y="185.18" pressure="1.0"/>
    <point x="289.41" y="177.62" pressure="0.99"/>
    <point x="294.24" y="171.09" pressure="0.95"/>
    <point x="299.34" y="164.77" pressure="0.9"/>
    <point x="304.78" y="158.75" pressure="0.82"/>
    <point x="309.35" y="152.03" pressure="0.74"/>
  </stroke>
  <stroke id="91" atlas="0" sx="963" sy="139" w="57" h="78" x="263" y="23" layer="0" colour="#A15C34" size="16.24">
    <point x="273.5" y="33.5" pressure="0.74"/>
    <point x="281.3" y="35.77" pressure="0.82"/>
    <point x="289.04" y="38.2" pressure="0.9"/>
    <point x="296.69" y="40.93" pressure="0.95"/>
    <point x="303.65" y="45.12" pressure="0.99"/>
    <point x="309.22" y="51.03" pressure="1.0"/>
    <point x="312.65" y="58.39" pressure="0.99"/>
    <point x="314.66" y="66.25" pressure="0.95"/>
    <point x="315.59" y="74.32" pressure="0.9"/>
    <point x="316.12" y="82.42" pressure="0.82"/>
    <point x="319.1" y="89.98" pressure="0.74"/>
  </stroke>
  <stroke id="92" atlas="0" sx="1153" sy="297" w="96" h="43" x="49" y="67" layer="0" colour="#FC9F3C" size="16.24">
    <point x="134.5" y="92.5" pressure="0.74"/>
    <point x="126.72" y="94.82" pressure="0.82"/>
    <point x="118.99" y="97.32" pressure="0.9"/>
    <point x="110.96" y="98.53" pressure="0.95"/>
    <point x="102.85" y="98.31" pressure="0.99"/>
    <point x="94.92" y="96.54" pressure="1.0"/>
    <point x="87.39" y="93.51" pressure="0.99"/>
    <point x="80.38" y="89.41" pressure="0.95"/>
    <point x="73.24" y="85.54" pressure="0.9"/>
    <point x="66.06" y="81.76" pressure="0.82"/>
    <point x="59.26" y="77.31" pressure="0.74"/>
  </stroke>
  <stroke id="93" atlas="0" sx="1864" sy="229" w="61" h="53" x="0" y="16" layer="0" colour="#B9521F" size="16.24">
    <point x="50.5" y="26.5" pressure="0.76"/>
    <point x="43.58" y="30.74" pressure="0.87"/>
    <point x="36.69" y="35.05" pressure="0.95"/>
    <point x="29.98" y="39.62" pressure="0.99"/>
    <point x="23.32" y="44.26" pressure="0.99"/>
    <point x="16.61" y="48.84" pressure="0.95"/>
    <point x="9.98" y="53.53" pressure="0.87"/>
    <point x="3.24" y="58.05" pressure="0.76"/>
  </stroke>
  <stroke id="94" atlas="0" sx="680" sy="350" w="40" h="37" x="280" y="114" layer="0" colour="#894C29" size="16.24">
    <point x="290.5" y="124.5" pressure="0.79"/>
    <point x="296.83" y="129.58" pressure="0.94"/>
    <point x="304.21" y="132.98" pressure="1.0"/>
    <point x="311.7" y="136.11" pressure="0.94"/>
    <point x="318.94" y="139.79" pressure="0.79"/>
  </stroke>
  <stroke id="95" atlas="0" sx="1235" sy="139" w="136" h="74" x="63" y="82" layer="0" colour="#73412E" size="16.24">
    <point x="188.5" y="145.5" pressure="0.73"/>
    <point x="180.85" y="142.77" pressure="0.78"/>
    <point x="172.97" y="140.84" pressure="0.83"/>
    <point x="164.86" y="141.39" pressure="0.88"/>
    <point x="156.81" y="140.33" pressure="0.92"/>
    <point x="148.83" y="138.86" pressure="0.96"/>
    <point x="141.06" y="136.49" pressure="0.98"/>
    <point x="134.03" y="132.42" pressure="0.99"/>
    <point x="126.53" y="129.31" pressure="1.0"/>
    <point x="118.81" y="126.8" pressure="0.99"/>
    <point x="112.25" y="122.02" pressure="0.98"/>
    <point x="106.7" y="116.09" pressure="0.96"/>
    <point x="100.21" y="111.21" pressure="0.92"/>
    <point x="93.83" y="106.18" pressure="0.88"/>
    <point x="87.31" y="101.35" pressure="0.83"/>
    <point x="80.16" y="97.5" pressure="0.78"/>
    <point x="74.01" y="92.2" pressure="0.73"/>
  </stroke>
  <stroke id="96" atlas="0" sx="1228" sy="350" w="99" h="36" x="87" y="56" layer="0" colour="#AF4F1E" size="16.24">
    <point x="175.5" y="70.5" pressure="0.74"/>
    <point x="167.43" y="69.6" pressure="0.82"/>
    <point x="159.37" y="68.59" pressure="0.9"/>
    <point x="151.29" y="67.85" pressure="0.95"/>
    <point x="143.18" y="67.36" pressure="0.99"/>
    <point x="135.06" y="67.34" pressure="1.0"/>
    <point x="126.96" y="67.93" pressure="0.99"/>
    <point x="118.98" y="69.41" pressure="0.95"/>
    <point x="111.29" y="72.03" pressure="0.9"/>
    <point x="104.1" y="75.8" pressure="0.82"/>
    <point x="97.81" y="80.93" pressure="0.74"/>
  </stroke>
  <stroke id="97" atlas="0" sx="228" sy="350" w="27" h="40" x="293" y="117" layer="0" colour="#A04F29" size="16.24">
    <point x="303.5" y="146.5" pressure="0.81"/>
    <point x="306.88" y="139.12" pressure="0.98"/>
    <point x="311.95" y="132.78" pressure="0.98"/>
    <point x="318.75" y="128.33" pressure="0.81"/>
  </stroke>
  <stroke id="98" atlas="0" sx="1526" sy="0" w="80" h="91" x="240" y="149" layer="0" colour="#7D4524" size="16.24">
    <point x="250.5" y="236.5" pressure="0.73"/>
    <point x="256.16" y="230.68" pressure="0.8"/>
    <point x="261.56" y="224.61" pressure="0.86"/>
    <point x="267.1" y="218.68" pressure="0.91"/>
    <point x="272.48" y="212.59" pressure="0.95"/>
    <point x="277.17" y="205.97" pressure="0.98"/>
    <point x="282.86" y="200.17" pressure="1.0"/>
    <point x="289.59" y="195.63" pressure="1.0"/>
    <point x="297.1" y="192.53" pressure="0.98"/>
    <point x="304.12" y="188.46" pressure="0.95"/>
    <point x="309.61" y="182.48" pressure="0.91"/>
    <point x="313.28" y="175.23" pressure="0.86"/>
    <point x="316.05" y="167.6" pressure="0.8"/>
    <point x="318.67" y="159.91" pressure="0.73"/>
  </stroke>
  <stroke id="99" atlas="0" sx="194" sy="139" w="51" h="86" x="233" y="0" layer="0" colour="#CE773C" size="16.24">
    <point x="243.5" y="2.5" pressure="0.74"/>
    <point x="247.94" y="9.3" pressure="0.82"/>
    <point x="254.01" y="14.7" pressure="0.9"/>
    <point x="258.58" y="21.41" pressure="0.95"/>
    <point x="261.83" y="28.85" pressure="0.99"/>
    <point x="266.53" y="35.47" pressure="1.0"/>
    <point x="269.31" y="43.1" pressure="0.99"/>
    <point x="271.88" y="50.81" pressure="0.95"/>
    <point x="272.55" y="58.9" pressure="0.9"/>
    <point x="273.37" y="66.98" pressure="0.82"/>
    <point x="272.37" y="75.03" pressure="0.74"/>
  </stroke>
  <stroke id="100" atlas="0" sx="445" sy="0" w="106" h="109" x="152" y="33" layer="0" colour="#DC7A3D" size="16.24">
    <point x="247.5" y="43.5" pressure="0.73"/>
    <point x="243.15" y="50.35" pressure="0.78"/>
    <point x="240.31" y="57.96" pressure="0.83"/>
    <point x="236.14" y="64.93" pressure="0.88"/>
    <point x="232.72" y="72.29" pressure="0.92"/>
    <point x="227.59" y="78.59" pressure="0.96"/>
    <point x="222.85" y="85.18" pressure="0.98"/>
    <point x="218.53" y="92.06" pressure="0.99"/>
    <point x="214.33" y="99.01" pressure="1.0"/>
    <point x="209.97" y="105.86" pressure="0.99"/>
    <point x="205.16" y="112.4" pressure="0.98"/>
    <point x="199.8" y="118.5" pressure="0.96"/>
    <point x="193.71" y="123.87" pressure="0.92"/>
    <point x="186.59" y="127.78" pressure="0.88"/>
    <point x="178.63" y="129.37" pressure="0.83"/>
    <point x="170.61" y="130.63" pressure="0.78"/>
    <point x="162.58" y="131.84" pressure="0.73"/>
  </stroke>
  <stroke id="101" atlas="0" sx="735" sy="297" w="45" h="46" x="0" y="23" layer="0" colour="#BB501F" size="16.24">
    <point x="34.5" y="33.5" pressure="0.78"/>
    <point x="28.12" y="38.52" pressure="0.91"/>
    <point x="21.68" y="43.47" pressure="0.99"/>
    <point x="15.16" y="48.3" pressure="0.99"/>
    <point x="8.63" y="53.14" pressure="0.91"/>
    <point x="1.98" y="57.79" pressure="0.78"/>
  </stroke>
  <stroke id="102" atlas="0" sx="892" sy="139" w="70" h="78" x="17" y="38" layer="0" colour="#AC512A" size="16.24">
    <point x="27.5" y="105.5" pressure="0.74"/>
    <point x="28.83" y="97.49" pressure="0.82"/>
    <point x="30.55" y="89.55" pressure="0.9"/>
    <point x="32.45" y="81.66" pressure="0.95"/>
    <point x="36.47" y="74.6" pressure="0.99"/>
    <point x="41.47" y="68.21" pressure="1.0"/>
    <point x="47.28" y="62.54" pressure="0.99"/>
    <point x="54.04" y="58.03" pressure="0.95"/>
    <point x="61.7" y="55.35" pressure="0.9"/>
    <point x="69.46" y="52.96" pressure="0.82"/>
    <point x="76.36" y="48.68" pressure="0.74"/>
  </stroke>
  <stroke id="103" atlas="0" sx="633" sy="0" w="47" h="107" x="142" y="133" layer="0" colour="#5A2315" size="16.24">
    <point x="173.5" y="143.5" pressure="0.73"/>
    <point x="173.26" y="151.62" pressure="0.8"/>
    <point x="174.03" y="159.7" pressure="0.86"/>
    <point x="174.55" y="167.8" pressure="0.91"/>
    <point x="174.47" y="175.92" pressure="0.95"/>
    <point x="174.67" y="184.04" pressure="0.98"/>
    <point x="175.65" y="192.1" pressure="1.0"/>
    <point x="177.66" y="199.97" pressure="1.0"/>
    <point x="177.47" y="208.09" pressure="0.98"/>
    <point x="175.02" y="215.83" pressure="0.95"/>
    <point x="171.01" y="222.89" pressure="0.91"/>
    <point x="165.72" y="229.05" pressure="0.86"/>
    <point x="159.34" y="234.07" pressure="0.8"/>
    <point x="152.31" y="238.15" pressure="0.73"/>
  </stroke>
  <stroke id="104" atlas="0" sx="0" sy="139" w="63" h="89" x="221" y="117" layer="0" colour="#D0723B" size="16.24">
    <point x="273.5" y="127.5" pressure="0.74"/>
    <point x="266.78" y="132.05" pressure="0.82"/>
    <point x="261.24" y="137.99" pressure="0.9"/>
    <point x="256.98" y="144.91" pressure="0.95"/>
    <point x="253.52" y="152.25" pressure="0.99"/>
    <point x="249.56" y="159.34" pressure="1.0"/>
    <point x="244.81" y="165.93" pressure="0.99"/>
    <point x="242.1" y="173.58" pressure="0.95"/>
    <point x="238.43" y="180.83" pressure="0.9"/>
    <point x="235.08" y="188.22" pressure="0.82"/>
    <point x="232.06" y="195.76" pressure="0.74"/>
  </stroke>
  <stroke id="105" atlas="0" sx="1668" sy="0" w="54" h="91" x="53" y="119" layer="0" colour="#670F05" size="16.24">
    <point x="96.5" y="199.5" pressure="0.74"/>
    <point x="90.86" y="193.66" pressure="0.82"/>
    <point x="85.24" y="187.8" pressure="0.9"/>
    <point x="79.9" y="181.68" pressure="0.95"/>
    <point x="75.07" y="175.16" pressure="0.99"/>
    <point x="70.8" y="168.24" pressure="1.0"/>
    <point x="67.15" y="160.99" pressure="0.99"/>
    <point x="64.62" y="153.28" pressure="0.95"/>
    <point x="63.96" y="145.18" pressure="0.9"/>
    <point x="65.1" y="137.14" pressure="0.82"/>
    <point x="67.49" y="129.38" pressure="0.74"/>
  </stroke>
  <stroke id="106" atlas="0" sx="1328" sy="350" w="89" h="36" x="0" y="10" layer="0" colour="#21140C" size="16.24">
    <point x="2.5" y="20.5" pressure="0.74"/>
    <point x="9.2" y="25.08" pressure="0.82"/>
    <point x="15.46" y="30.26" pressure="0.9"/>
    <point x="22.99" y="33.3" pressure="0.95"/>
    <point x="31.02" y="34.53" pressure="0.99"/>
    <point x="39.13" y="34.22" pressure="1.0"/>
    <point x="47.07" y="32.51" pressure="0.99"/>
    <point x="54.96" y="30.58" pressure="0.95"/>
    <point x="62.79" y="28.46" pressure="0.9"/>
    <point x="70.54" y="26.03" pressure="0.82"/>
    <point x="78.53" y="24.56" pressure="0.74"/>
  </stroke>
  <stroke id="107" atlas="0" sx="1021" sy="139" w="70" h="76" x="158" y="49" layer="0" colour="#AF5F2B" size="16.24">
    <point x="168.5" y="59.5" pressure="0.74"/>
    <point x="176.11" y="62.33" pressure="0.82"/>
    <point x="183.61" y="65.44" pressure="0.9"/>
    <point x="190.91" y="69.0" pressure="0.95"/>
    <point x="197.87" y="73.19" pressure="0.99"/>
    <point x="204.34" y="78.09" pressure="1.0"/>
    <point x="209.97" y="83.94" pressure="0.99"/>
    <point x="214.16" y="90.9" pressure="0.95"/>
    <point x="216.51" y="98.67" pressure="0.9"/>
    <point x="217.2" y="106.76" pressure="0.82"/>
    <point x="216.29" y="114.83" pressure="0.74"/>
  </stroke>
  <stroke id="108" atlas="0" sx="602" sy="391" w="19" h="30" x="0" y="172" layer="0" colour="#CC8C5D" size="16.24">
    <point x="7.5" y="183.5" pressure="0.91"/>
    <point x="3.19" y="190.38" pressure="0.91"/>
  </stroke>
  <stroke id="109" atlas="0" sx="352" sy="297" w="38" h="51" x="282" y="169" layer="0" colour="#8D431F" size="16.24">
    <point x="292.5" y="179.5" pressure="0.78"/>
    <point x="298.67" y="184.77" pressure="0.91"/>
    <point x="304.46" y="190.47" pressure="0.99"/>
    <point x="308.87" y="197.29" pressure="0.99"/>
    <point x="312.97" y="204.3" pressure="0.91"/>
    <point x="319.0" y="209.73" pressure="0.78"/>
  </stroke>
  <stroke id="110" atlas="0" sx="835" sy="0" w="32" h="101" x="41" y="98" layer="0" colour="#99260E" size="16.24">
    <point x="51.5" y="108.5" pressure="0.74"/>
    <point x="54.7" y="115.96" pressure="0.82"/>
    <point x="56.89" y="123.78" pressure="0.9"/>
    <point x="57.41" y="131.88" pressure="0.95"/>
    <point x="58.13" y="139.97" pressure="0.99"/>
    <point x="60.95" y="147.59" pressure="1.0"/>
    <point x="61.45" y="155.69" pressure="0.99"/>
    <point x="60.73" y="163.78" pressure="0.95"/>
    <point x="60.08" y="171.87" pressure="0.9"/>
    <point x="60.27" y="179.99" pressure="0.82"/>
    <point x="61.83" y="187.96" pressure="0.74"/>
  </stroke>
  <stroke id="111" atlas="0" sx="1136" sy="139" w="78" h="75" x="121" y="149" layer="0" colour="#9E7E65" size="16.24">
    <point x="188.5" y="159.5" pressure="0.74"/>
    <point x="181.36" y="163.36" pressure="0.82"/>
    <point x="174.66" y="167.95" pressure="0.9"/>
    <point x="168.88" y="173.65" pressure="0.95"/>
    <point x="164.18" y="180.28" pressure="0.99"/>
    <point x="161.08" y="187.78" pressure="1.0"/>
    <point x="157.69" y="195.16" pressure="0.99"/>
    <point x="152.66" y="201.54" pressure="0.95"/>
    <point x="146.31" y="206.59" pressure="0.9"/>
    <point x="139.12" y="210.37" pressure="0.82"/>
    <point x="131.53" y="213.25" pressure="0.74"/>
  </stroke>
  <stroke id="112" atlas="0" sx="1250" sy="297" w="94" h="43" x="137" y="110" layer="0" colour="#A52810" size="16.24">
    <point x="220.5" y="120.5" pressure="0.74"/>
    <point x="214.79" y="126.27" pressure="0.82"/>
    <point x="209.87" y="132.74" pressure="0.9"/>
    <point x="203.51" y="137.78" pressure="0.95"/>
    <point x="195.9" y="140.61" pressure="0.99"/>
    <point x="187.79" y="140.96" pressure="1.0"/>
    <point x="179.77" y="139.67" pressure="0.99"/>
    <point x="171.66" y="139.27" pressure="0.95"/>
    <point x="163.71" y="140.89" pressure="0.9"/>
    <point x="155.62" y="140.13" pressure="0.82"/>
    <point x="147.56" y="139.16" pressure="0.74"/>
  </stroke>
  <stroke id="113" atlas="0" sx="1561" sy="350" w="100" h="35" x="73" y="195" layer="0" colour="#300602" size="16.24">
    <point x="162.5" y="205.5" pressure="0.74"/>
    <point x="154.98" y="208.57" pressure="0.82"/>
    <point x="147.23" y="211.0" pressure="0.9"/>
    <point x="139.3" y="212.71" pressure="0.95"/>
    <point x="131.28" y="213.99" pressure="0.99"/>
    <point x="123.26" y="215.27" pressure="1.0"/>
    <point x="115.29" y="216.82" pressure="0.99"/>
    <point x="107.28" y="218.18" pressure="0.95"/>
    <point x="99.18" y="217.72" pressure="0.9"/>
    <point x="91.63" y="214.72" pressure="0.82"/>
    <point x="83.54" y="214.04" pressure="0.74"/>
  </stroke>
  <stroke id="114" atlas="0" sx="1206" sy="391" w="31" h="26" x="223" y="214" layer="0" colour="#712E16" size="16.24">
    <point x="242.5" y="225.5" pressure="0.85"/>
    <point x="238.56" y="232.6" pressure="1.0"/>
    <point x="234.23" y="239.47" pressure="0.85"/>
  </stroke>
  <stroke id="115" atlas="0" sx="175" sy="0" w="39" h="116" x="40" y="74" layer="0" colour="#7A1606" size="16.24">
    <point x="68.5" y="179.5" pressure="0.74"/>
    <point x="65.01" y="172.17" pressure="0.81"/>
    <point x="61.73" y="164.74" pressure="0.87"/>
    <point x="59.05" y="157.07" pressure="0.92"/>
    <point x="57.89" y="149.04" pressure="0.97"/>
    <point x="58.36" y="140.93" pressure="0.99"/>
    <point x="56.46" y="133.04" pressure="1.0"/>
    <point x="54.25" y="125.23" pressure="0.99"/>
    <point x="53.54" y="117.14" pressure="0.97"/>
    <point x="53.95" y="109.03" pressure="0.92"/>
    <point x="53.0" y="100.97" pressure="0.87"/>
    <point x="50.75" y="93.16" pressure="0.81"/>
    <point x="50.78" y="85.04" pressure="0.74"/>
  </stroke>
  <stroke id="116" atlas="0" sx="1323" sy="0" w="52" h="94" x="155" y="143" layer="0" colour="#450C05" size="16.24">
    <point x="165.5" y="153.5" pressure="0.74"/>
    <point x="170.59" y="159.82" pressure="0.82"/>
    <point x="175.4" y="166.37" pressure="0.9"/>
    <point x="178.68" y="173.8" pressure="0.95"/>
    <point x="181.49" y="181.41" pressure="0.99"/>
    <point x="183.94" y="189.16" pressure="1.0"/>
    <point x="187.47" y="196.47" pressure="0.99"/>
    <point x="192.46" y="202.87" pressure="0.95"/>
    <point x="195.37" y="210.45" pressure="0.9"/>
    <point x="195.82" y="218.56" pressure="0.82"/>
    <point x="193.94" y="226.46" pressure="0.74"/>
  </stroke>
  <stroke id="117" atlas="0" sx="527" sy="391" w="47" h="30" x="273" y="99" layer="0" colour="#C46835" size="16.24">
    <point x="283.5" y="118.5" pressure="0.79"/>
    <point x="290.11" y="113.78" pressure="0.94"/>
    <point x="297.84" y="111.31" pressure="1.0"/>
    <point x="305.96" y="111.13" pressure="0.94"/>
    <point x="314.06" y="111.71" pressure="0.79"/>
  </stroke>
  <stroke id="118" atlas="0" sx="517" sy="229" w="89" h="64" x="100" y="111" layer="0" colour="#9B2C16" size="16.24">
    <point x="110.5" y="164.5" pressure="0.74"/>
    <point x="117.85" y="161.05" pressure="0.82"/>
    <point x="125.19" y="157.57" pressure="0.9"/>
    <point x="131.85" y="152.93" pressure="0.95"/>
    <point x="137.83" y="147.44" pressure="0.99"/>
    <point x="143.75" y="141.88" pressure="1.0"/>
    <point x="150.98" y="138.17" pressure="0.99"/>
    <point x="156.93" y="132.65" pressure="0.95"/>
    <point x="163.75" y="128.25" pressure="0.9"/>
    <point x="171.06" y="124.71" pressure="0.82"/>
    <point x="178.6" y="121.7" pressure="0.74"/>
  </stroke>
  <stroke id="119" atlas="0" sx="1925" sy="0" w="64" h="89" x="58" y="71" layer="0" colour="#A0290F" size="16.24">
    <point x="68.5" y="81.5" pressure="0.74"/>
    <point x="73.19" y="88.13" pressure="0.82"/>
    <point x="78.93" y="93.87" pressure="0.9"/>
    <point x="83.52" y="100.57" pressure="0.95"/>
    <point x="87.32" y="107.75" pressure="0.99"/>
    <point x="90.83" y="115.07" pressure="1.0"/>
    <point x="94.65" y="122.24" pressure="0.99"/>
    <point x="97.29" y="129.91" pressure="0.95"/>
    <point x="101.76" y="136.7" pressure="0.9"/>
    <point x="107.2" y="142.72" pressure="0.82"/>
    <point x="111.55" y="149.58" pressure="0.74"/>
  </stroke>
  <stroke id="120" atlas="0" sx="2005" sy="391" w="15" h="23" x="0" y="122" layer="0" colour="#C27C4C" size="16.24">
    <point x="3.5" y="133.5" pressure="1.0"/>
  </stroke>
  <stroke id="121" atlas="0" sx="1044" sy="229" w="87" h="58" x="18" y="182" layer="0" colour="#090201" size="16.24">
    <point x="94.5" y="236.5" pressure="0.74"/>
    <point x="86.66" y="234.4" pressure="0.82"/>
    <point x="79.08" y="231.48" pressure="0.9"/>
    <point x="71.71" y="228.07" pressure="0.95"/>
    <point x="64.53" y="224.28" pressure="0.99"/>
    <point x="57.62" y="220.02" pressure="1.0"/>
    <point x="50.99" y="215.32" pressure="0.99"/>
    <point x="44.72" y="210.17" pressure="0.95"/>
    <point x="38.81" y="204.59" pressure="0.9"/>
    <point x="33.31" y="198.62" pressure="0.82"/>
    <point x="28.27" y="192.25" pressure="0.74"/>
  </stroke>
  <stroke id="122" atlas="0" sx="692" sy="139" w="43" h="83" x="5" y="0" layer="0" colour="#160E08" size="16.24">
    <point x="15.5" y="5.5" pressure="0.74"/>
    <point x="21.33" y="11.16" pressure="0.82"/>
    <point x="27.69" y="16.2" pressure="0.9"/>
    <point x="32.96" y="22.38" pressure="0.95"/>
    <point x="36.02" y="29.9" pressure="0.99"/>
    <point x="36.83" y="37.98" pressure="1.0"/>
    <point x="35.85" y="46.04" pressure="0.99"/>
    <point x="33.54" y="53.83" pressure="0.95"/>
    <point x="29.68" y="60.97" pressure="0.9"/>
    <point x="24.57" y="67.28" pressure="0.82"/>
    <point x="18.66" y="72.84" pressure="0.74"/>
  </stroke>
  <stroke id="123" atlas="0" sx="223" sy="391" w="99" h="31" x="98" y="0" layer="0" colour="#E9C4AB" size="16.24">
    <point x="186.5" y="20.5" pressure="0.74"/>
    <point x="179.15" y="17.05" pressure="0.82"/>
    <point x="171.71" y="13.79" pressure="0.9"/>
    <point x="164.11" y="10.94" pressure="0.95"/>
    <point x="156.36" y="8.53" pressure="0.99"/>
    <point x="148.46" y="6.64" pressure="1.0"/>
    <point x="140.45" y="5.29" pressure="0.99"/>
    <point x="132.35" y="4.72" pressure="0.95"/>
    <point x="124.25" y="5.27" pressure="0.9"/>
    <point x="116.2" y="6.3" pressure="0.82"/>
    <point x="108.57" y="9.09" pressure="0.74"/>
  </stroke>
  <stroke id="124" atlas="0" sx="1092" sy="139" w="43" h="76" x="85" y="0" layer="0" colour="#C9AB8E" size="16.24">
    <point x="95.5" y="65.5" pressure="0.75"/>
    <point x="95.67" y="57.38" pressure="0.85"/>
    <point x="96.2" y="49.28" pressure="0.93"/>
    <point x="97.32" y="41.24" pressure="0.98"/>
    <point x="99.45" y="33.4" pressure="1.0"/>
    <point x="102.56" y="25.9" pressure="0.98"/>
    <point x="106.61" y="18.86" pressure="0.93"/>
    <point x="111.56" y="12.42" pressure="0.85"/>
    <point x="117.36" y="6.74" pressure="0.75"/>
  </stroke>
  <stroke id="125" atlas="0" sx="1397" sy="391" w="30" h="25" x="290" y="83" layer="0" colour="#A86E46" size="16.24">
    <point x="301.5" y="96.5" pressure="0.85"/>
    <point x="309.6" y="95.93" pressure="1.0"/>
    <point x="317.55" y="94.28" pressure="0.85"/>
  </stroke>
  <stroke id="126" atlas="0" sx="868" sy="0" w="32" h="101" x="38" y="72" layer="0" colour="#C03817" size="16.24">
    <point x="48.5" y="162.5" pressure="0.74"/>
    <point x="51.36" y="154.9" pressure="0.82"/>
    <point x="53.65" y="147.11" pressure="0.9"/>
    <point x="55.16" y="139.13" pressure="0.95"/>
    <point x="54.74" y="131.02" pressure="0.99"/>
    <point x="54.41" y="122.91" pressure="1.0"/>
    <point x="55.39" y="114.85" pressure="0.99"/>
    <point x="56.05" y="106.75" pressure="0.95"/>
    <point x="55.96" y="98.64" pressure="0.9"/>
    <point x="58.14" y="90.81" pressure="0.82"/>
    <point x="59.78" y="82.86" pressure="0.74"/>
  </stroke>
  <stroke id="127" atlas="0" sx="0" sy="391" w="100" h="32" x="113" y="31" layer="0" colour="#AB7343" size="16.24">
    <point x="123.5" y="52.5" pressure="0.74"/>
    <point x="131.09" y="49.61" pressure="0.82"/>
    <point x="138.75" y="46.93" pressure="0.9"/>
    <point x="146.6" y="44.83" pressure="0.95"/>
    <point x="154.61" y="43.5" pressure="0.99"/>
    <point x="162.71" y="42.97" pressure="1.0"/>
    <point x="170.82" y="43.32" pressure="0.99"/>
    <point x="178.85" y="44.53" pressure="0.95"/>
    <point x="186.72" y="46.55" pressure="0.9"/>
    <point x="194.38" y="49.24" pressure="0.82"/>
    <point x="201.91" y="52.27" pressure="0.74"/>
  </stroke>
  <stroke id="128" atlas="0" sx="1389" sy="297" w="99" h="42" x="194" y="0" layer="0" colour="#A25323" size="16.24">
    <point x="204.5" y="10.5" pressure="0.74"/>
    <point x="212.52" y="11.76" pressure="0.82"/>
    <point x="220.12" y="14.62" pressure="0.9"/>
    <point x="228.09" y="16.18" pressure="0.95"/>
    <point x="236.15" y="17.19" pressure="0.99"/>
    <point x="243.55" y="20.52" pressure="1.0"/>
    <point x="251.05" y="23.64" pressure="0.99"/>
    <point x="259.14" y="24.28" pressure="0.95"/>
    <point x="266.71" y="27.23" pressure="0.9"/>
    <point x="274.56" y="29.29" pressure="0.82"/>
    <point x="282.42" y="31.35" pressure="0.74"/>
  </stroke>
  <stroke id="129" atlas="0" sx="2021" sy="391" w="15" h="23" x="305" y="177" layer="0" colour="#A54E22" size="16.24">
    <point x="316.5" y="188.5" pressure="1.0"/>
  </stroke>
  <stroke id="130" atlas="0" sx="768" sy="391" w="32" h="29" x="278" y="211" layer="0" colour="#8D4D27" size="16.24">
    <point x="298.5" y="222.5" pressure="0.85"/>
    <point x="293.47" y="228.88" pressure="1.0"/>
    <point x="288.82" y="235.53" pressure="0.85"/>
  </stroke>
  <stroke id="131" atlas="0" sx="731" sy="391" w="36" h="29" x="284" y="146" layer="0" colour="#72361C" size="16.24">
    <point x="294.5" y="156.5" pressure="0.81"/>
    <point x="301.89" y="159.86" pressure="0.98"/>
    <point x="309.97" y="160.73" pressure="0.98"/>
    <point x="317.47" y="163.83" pressure="0.81"/>
  </stroke>
  <stroke id="132" atlas="0" sx="96" sy="350" w="89" h="40" x="0" y="48" layer="0" colour="#91441F" size="16.24">
    <point x="0.5" y="77.5" pressure="0.74"/>
    <point x="8.59" y="76.79" pressure="0.82"/>
    <point x="16.57" y="75.31" pressure="0.9"/>
    <point x="24.36" y="73.02" pressure="0.95"/>
    <point x="32.2" y="70.91" pressure="0.99"/>
    <point x="40.32" y="71.18" pressure="1.0"/>
    <point x="48.43" y="70.85" pressure="0.99"/>
    <point x="56.17" y="68.37" pressure="0.95"/>
    <point x="63.74" y="65.45" pressure="0.9"/>
    <point x="71.31" y="62.5" pressure="0.82"/>
    <point x="78.51" y="58.74" pressure="0.74"/>
  </stroke>
  <stroke id="133" atlas="0" sx="1849" sy="350" w="36" h="33" x="0" y="199" layer="0" colour="#D3A881" size="16.24">
    <point x="25.5" y="221.5" pressure="0.81"/>
    <point x="18.73" y="217.02" pressure="0.98"/>
    <point x="11.07" y="214.32" pressure="0.98"/>
    <point x="4.44" y="209.63" pressure="0.81"/>
  </stroke>
  <stroke id="134" atlas="0" sx="1851" sy="139" w="84" h="69" x="194" y="171" layer="0" colour="#150502" size="16.24">
    <point x="204.5" y="229.5" pressure="0.74"/>
    <point x="212.01" y="226.42" pressure="0.82"/>
    <point x="219.5" y="223.27" pressure="0.9"/>
    <point x="226.91" y="219.96" pressure="0.95"/>
    <point x="234.37" y="216.76" pressure="0.99"/>
    <point x="241.28" y="212.49" pressure="1.0"/>
    <point x="247.7" y="207.51" pressure="0.99"/>
    <point x="253.5" y="201.83" pressure="0.95"/>
    <point x="258.72" y="195.61" pressure="0.9"/>
    <point x="263.35" y="188.94" pressure="0.82"/>
    <point x="267.35" y="181.87" pressure="0.74"/>
  </stroke>
  <stroke id="135" atlas="0" sx="953" sy="0" w="32" h="100" x="211" y="108" layer="0" colour="#C22F10" size="16.24">
    <point x="232.5" y="118.5" pressure="0.74"/>
    <point x="229.33" y="125.98" pressure="0.82"/>
    <point x="226.04" y="133.4" pressure="0.9"/>
    <point x="223.9" y="141.23" pressure="0.95"/>
    <point x="222.97" y="149.3" pressure="0.99"/>
    <point x="223.22" y="157.41" pressure="1.0"/>
    <point x="223.99" y="165.5" pressure="0.99"/>
    <point x="224.44" y="173.6" pressure="0.95"/>
    <point x="224.69" y="181.72" pressure="0.9"/>
    <point x="224.32" y="189.83" pressure="0.82"/>
    <point x="223.13" y="197.86" pressure="0.74"/>
  </stroke>
  <stroke id="136" atlas="0" sx="1845" sy="391" w="28" h="23" x="2" y="217" layer="0" colour="#F5CAA0" size="16.24">
    <point x="18.5" y="228.5" pressure="0.91"/>
    <point x="13.16" y="234.62" pressure="0.91"/>
  </stroke>
  <stroke id="137" atlas="0" sx="1559" sy="139" w="81" h="73" x="135" y="143" layer="0" colour="#240302" size="16.24">
    <point x="145.5" y="153.5" pressure="0.74"/>
    <point x="152.18" y="158.12" pressure="0.82"/>
    <point x="159.0" y="162.53" pressure="0.9"/>
    <point x="166.68" y="165.14" pressure="0.95"/>
    <point x="173.52" y="169.52" pressure="0.99"/>
    <point x="179.0" y="175.51" pressure="1.0"/>
    <point x="183.82" y="182.05" pressure="0.99"/>
    <point x="187.7" y="189.18" pressure="0.95"/>
    <point x="193.29" y="195.07" pressure="0.9"/>
    <point x="200.06" y="199.56" pressure="0.82"/>
    <point x="205.71" y="205.38" pressure="0.74"/>
  </stroke>
  <stroke id="138" atlas="0" sx="1589" sy="297" w="98" h="42" x="68" y="189" layer="0" colour="#1A0401" size="16.24">
    <point x="155.5" y="199.5" pressure="0.74"/>
    <point x="149.19" y="204.61" pressure="0.82"/>
    <point x="142.03" y="208.44" pressure="0.9"/>
    <point x="134.41" y="211.25" pressure="0.95"/>
    <point x="126.62" y="213.53" pressure="0.99"/>
    <point x="118.85" y="215.89" pressure="1.0"/>
    <point x="111.05" y="218.15" pressure="0.99"/>
    <point x="103.02" y="219.33" pressure="0.95"/>
    <point x="95.01" y="217.95" pressure="0.9"/>
    <point x="86.9" y="218.15" pressure="0.82"/>
    <point x="78.82" y="217.33" pressure="0.74"/>
  </stroke>
  <stroke id="139" atlas="0" sx="1917" sy="350" w="101" h="32" x="214" y="9" layer="0" colour="#DB7338" size="16.24">
    <point x="224.5" y="30.5" pressure="0.74"/>
    <point x="232.37" y="28.49" pressure="0.82"/>
    <point x="240.46" y="27.79" pressure="0.9"/>
    <point x="248.54" y="28.51" pressure="0.95"/>
    <point x="256.62" y="27.66" pressure="0.99"/>
    <point x="264.15" y="24.63" pressure="1.0"/>
    <point x="272.19" y="23.45" pressure="0.99"/>
    <point x="280.29" y="22.93" pressure="0.95"/>
    <point x="288.3" y="21.61" pressure="0.9"/>
    <point x="296.18" y="19.65" pressure="0.82"/>
    <point x="304.29" y="20.13" pressure="0.74"/>
  </stroke>
  <stroke id="140" atlas="0" sx="1132" sy="229" w="85" h="58" x="81" y="55" layer="0" colour="#A7461A" size="16.24">
    <point x="155.5" y="65.5" pressure="0.74"/>
    <point x="147.42" y="66.34" pressure="0.82"/>
    <point x="139.34" y="67.15" pressure="0.9"/>
    <point x="131.3" y="68.26" pressure="0.95"/>
    <point x="123.32" y="69.74" pressure="0.99"/>
    <point x="115.68" y="72.49" pressure="1.0"/>
    <point x="108.56" y="76.4" pressure="0.99"/>
    <point x="102.17" y="81.41" pressure="0.95"/>
    <point x="97.2" y="87.83" pressure="0.9"/>
    <point x="93.26" y="94.93" pressure="0.82"/>
    <point x="91.28" y="102.81" pressure="0.74"/>
  </stroke>
  <stroke id="141" atlas="0" sx="310" sy="0" w="69" h="110" x="182" y="54" layer="0" colour="#DA9A63" size="16.24">
    <point x="192.5" y="64.5" pressure="0.73"/>
    <point x="198.5" y="69.98" pressure="0.8"/>
    <point x="204.31" y="75.64" pressure="0.86"/>
    <point x="209.58" y="81.82" pressure="0.91"/>
    <point x="213.56" y="88.9" pressure="0.95"/>
    <point x="219.55" y="94.38" pressure="0.98"/>
    <point x="223.69" y="101.37" pressure="1.0"/>
    <point x="229.55" y="106.98" pressure="1.0"/>
    <point x="234.32" y="113.55" pressure="0.98"/>
    <point x="237.59" y="120.99" pressure="0.95"/>
    <point x="239.76" y="128.81" pressure="0.91"/>
    <point x="239.61" y="136.93" pressure="0.86"/>
    <point x="239.35" y="145.04" pressure="0.8"/>
    <point x="238.71" y="153.14" pressure="0.73"/>
  </stroke>
  <stroke id="142" atlas="0" sx="465" sy="297" w="36" h="49" x="165" y="191" layer="0" colour="#400D07" size="16.24">
    <point x="187.5" y="201.5" pressure="0.78"/>
    <point x="189.21" y="209.44" pressure="0.91"/>
    <point x="188.45" y="217.52" pressure="0.99"/>
    <point x="185.65" y="225.14" pressure="0.99"/>
    <point x="181.27" y="231.99" pressure="0.91"/>
    <point x="175.7" y="237.89" pressure="0.78"/>
  </stroke>
  <stroke id="143" atlas="0" sx="0" sy="0" w="67" h="138" x="245" y="38" layer="0" colour="#D2834F" size="16.24">
    <point x="301.5" y="48.5" pressure="0.73"/>
    <point x="295.78" y="54.27" pressure="0.78"/>
    <point x="290.43" y="60.37" pressure="0.83"/>
    <point x="286.4" y="67.42" pressure="0.88"/>
    <point x="281.54" y="73.93" pressure="0.92"/>
    <point x="278.08" y="81.27" pressure="0.96"/>
    <point x="274.44" y="88.53" pressure="0.98"/>
    <point x="271.66" y="96.16" pressure="0.99"/>
    <point x="267.24" y="102.97" pressure="1.0"/>
    <point x="262.6" y="109.64" pressure="0.99"/>
    <point x="260.27" y="117.41" pressure="0.98"/>
    <point x="259.45" y="125.49" pressure="0.96"/>
    <point x="259.05" y="133.6" pressure="0.92"/>
    <point x="258.88" y="141.72" pressure="0.88"/>
    <point x="258.69" y="149.84" pressure="0.83"/>
    <point x="258.39" y="157.95" pressure="0.78"/>
    <point x="255.61" y="165.58" pressure="0.73"/>
  </stroke>
  <stroke id="144" atlas="0" sx="125" sy="139" w="68" h="86" x="28" y="18" layer="0" colour="#B23617" size="16.24">
    <point x="38.5" y="93.5" pressure="0.74"/>
    <point x="43.03" y="86.76" pressure="0.82"/>
    <point x="47.8" y="80.19" pressure="0.9"/>
    <point x="52.11" y="73.31" pressure="0.95"/>
    <point x="56.73" y="66.63" pressure="0.99"/>
    <point x="62.1" y="60.54" pressure="1.0"/>
    <point x="68.31" y="55.31" pressure="0.99"/>
    <point x="74.11" y="49.63" pressure="0.95"/>
    <point x="78.14" y="42.58" pressure="0.9"/>
    <point x="81.74" y="35.3" pressure="0.82"/>
    <point x="85.88" y="28.31" pressure="0.74"/>
  </stroke>
  <stroke id="145" atlas="0" sx="298" sy="424" w="13" h="21" x="0" y="219" layer="0" colour="#D0A278" size="16.24">
    <point x="1.5" y="230.5" pressure="1.0"/>
  </stroke>
  <stroke id="146" atlas="0" sx="165" sy="391" w="57" h="32" x="154" y="0" layer="0" colour="#B76D44" size="16.24">
    <point x="200.5" y="21.5" pressure="0.78"/>
    <point x="193.74" y="17.0" pressure="0.91"/>
    <point x="186.94" y="12.57" pressure="0.99"/>
    <point x="179.98" y="8.37" pressure="0.99"/>
    <point x="172.7" y="4.79" pressure="0.91"/>
    <point x="165.08" y="1.97" pressure="0.78"/>
  </stroke>
  <stroke id="147" atlas="0" sx="879" sy="229" w="90" h="59" x="123" y="85" layer="0" colour="#EBAC72" size="16.24">
    <point x="202.5" y="95.5" pressure="0.74"/>
    <point x="197.45" y="101.86" pressure="0.82"/>
    <point x="191.88" y="107.77" pressure="0.9"/>
    <point x="185.85" y="113.21" pressure="0.95"/>
    <point x="179.29" y="118.0" pressure="0.99"/>
    <point x="172.34" y="122.19" pressure="1.0"/>
    <point x="165.04" y="125.74" pressure="0.99"/>
    <point x="157.45" y="128.63" pressure="0.95"/>
    <point x="149.63" y="130.83" pressure="0.9"/>
    <point x="141.66" y="132.36" pressure="0.82"/>
    <point x="133.57" y="133.1" pressure="0.74"/>
  </stroke>
  <stroke id="148" atlas="0" sx="186" sy="350" w="41" h="40" x="0" y="63" layer="0" colour="#A75026" size="16.24">
    <point x="30.5" y="73.5" pressure="0.79"/>
    <point x="23.9" y="78.22" pressure="0.94"/>
    <point x="17.34" y="83.01" pressure="1.0"/>
    <point x="10.62" y="87.57" pressure="0.94"/>
    <point x="3.84" y="92.04" pressure="0.79"/>
  </stroke>
  <stroke id="149" atlas="0" sx="1901" sy="391" w="24" h="23" x="296" y="102" layer="0" colour="#BF7748" size="16.24">
    <point x="307.5" y="113.5" pressure="0.91"/>
    <point x="315.62" y="113.34" pressure="0.91"/>
  </stroke>
  <stroke id="150" atlas="0" sx="380" sy="0" w="64" h="110" x="236" y="117" layer="0" colour="#B56030" size="16.24">
    <point x="289.5" y="216.5" pressure="0.73"/>
    <point x="283.61" y="210.91" pressure="0.8"/>
    <point x="279.02" y="204.21" pressure="0.86"/>
    <point x="273.09" y="198.66" pressure="0.91"/>
    <point x="265.77" y="195.16" pressure="0.95"/>
    <point x="259.72" y="189.74" pressure="0.98"/>
    <point x="255.01" y="183.13" pressure="1.0"/>
    <point x="252.52" y="175.4" pressure="1.0"/>
    <point x="251.57" y="167.33" pressure="0.98"/>
    <point x="248.36" y="159.88" pressure="0.95"/>
    <point x="247.43" y="151.81" pressure="0.91"/>
    <point x="248.85" y="143.81" pressure="0.86"/>
    <point x="250.41" y="135.84" pressure="0.8"/>
    <point x="251.74" y="127.83" pressure="0.73"/>
  </stroke>
  <stroke id="151" atlas="0" sx="1489" sy="297" w="99" h="42" x="115" y="26" layer="0" colour="#CD9868" size="16.24">
    <point x="125.5" y="36.5" pressure="0.74"/>
    <point x="133.59" y="37.22" pressure="0.82"/>
    <point x="141.65" y="38.22" pressure="0.9"/>
    <point x="149.67" y="39.46" pressure="0.95"/>
    <point x="157.65" y="40.95" pressure="0.99"/>
    <point x="165.59" y="42.68" pressure="1.0"/>
    <point x="173.42" y="44.82" pressure="0.99"/>
    <point x="181.12" y="47.41" pressure="0.95"/>
    <point x="188.64" y="50.45" pressure="0.9"/>
    <point x="196.0" y="53.9" pressure="0.82"/>
    <point x="203.21" y="57.62" pressure="0.74"/>
  </stroke>
  <stroke id="152" atlas="0" sx="1267" sy="0" w="55" h="94" x="212" y="5" layer="0" colour="#CA6E38" size="16.24">
    <point x="256.5" y="15.5" pressure="0.74"/>
    <point x="252.81" y="22.73" pressure="0.82"/>
    <point x="249.34" y="30.07" pressure="0.9"/>
    <point x="245.06" y="36.97" pressure="0.95"/>
    <point x="240.04" y="43.36" pressure="0.99"/>
    <point x="237.22" y="50.97" pressure="1.0"/>
    <point x="234.86" y="58.74" pressure="0.99"/>
    <point x="232.49" y="66.51" pressure="0.95"/>
    <point x="229.88" y="74.2" pressure="0.9"/>
    <point x="226.28" y="81.47" pressure="0.82"/>
    <point x="222.87" y="88.85" pressure="0.74"/>
  </stroke>
  <stroke id="153" atlas="0" sx="1033" sy="391" w="28" h="27" x="292" y="121" layer="0" colour="#A8562E" size="16.24">
    <point x="303.5" y="132.5" pressure="0.85"/>
    <point x="311.45" y="134.14" pressure="1.0"/>
    <point x="319.19" y="136.6" pressure="0.85"/>
  </stroke>
  <stroke id="154" atlas="0" sx="764" sy="0" w="43" h="102" x="236" y="0" layer="0" colour="#D47C42" size="16.24">
    <point x="268.5" y="5.5" pressure="0.74"/>
    <point x="268.36" y="13.62" pressure="0.81"/>
    <point x="267.1" y="21.64" pressure="0.88"/>
    <point x="266.38" y="29.73" pressure="0.94"/>
    <point x="263.57" y="37.35" pressure="0.98"/>
    <point x="261.1" y="45.08" pressure="1.0"/>
    <point x="259.65" y="53.07" pressure="1.0"/>
    <point x="257.03" y="60.75" pressure="0.98"/>
    <point x="254.73" y="68.54" pressure="0.94"/>
    <point x="251.09" y="75.8" pressure="0.88"/>
    <point x="247.63" y="83.15" pressure="0.81"/>
    <point x="246.47" y="91.19" pressure="0.74"/>
  </stroke>
  <stroke id="155" atlas="0" sx="1127" sy="350" w="100" h="36" x="115" y="108" layer="0" colour="#D09281" size="16.24">
    <point x="125.5" y="118.5" pressure="0.74"/>
    <point x="133.02" y="121.57" pressure="0.82"/>
    <point x="140.63" y="124.4" pressure="0.9"/>
    <point x="148.37" y="126.84" pressure="0.95"/>
    <point x="156.23" y="128.88" pressure="0.99"/>
    <point x="164.2" y="130.43" pressure="1.0"/>
    <point x="172.26" y="131.43" pressure="0.99"/>
    <point x="180.35" y="132.12" pressure="0.95"/>
    <point x="188.44" y="131.38" pressure="0.9"/>
    <point x="196.21" y="129.01" pressure="0.82"/>
    <point x="204.32" y="128.84" pressure="0.74"/>
  </stroke>
  <stroke id="156" atlas="0" sx="246" sy="139" w="77" h="85" x="243" y="0" layer="0" colour="#D97941" size="16.24">
    <point x="253.5" y="74.5" pressure="0.73"/>
    <point x="261.15" y="71.79" pressure="0.8"/>
    <point x="268.82" y="69.1" pressure="0.86"/>
    <point x="276.46" y="66.36" pressure="0.91"/>
    <point x="283.7" y="62.68" pressure="0.95"/>
    <point x="290.73" y="58.62" pressure="0.98"/>
    <point x="296.73" y="53.14" pressure="1.0"/>
    <point x="302.54" y="47.48" pressure="1.0"/>
    <point x="308.13" y="41.58" pressure="0.98"/>
    <point x="311.63" y="34.26" pressure="0.95"/>
    <point x="312.96" y="26.25" pressure="0.91"/>
    <point x="313.12" y="18.13" pressure="0.86"/>
    <point x="313.71" y="10.03" pressure="0.8"/>
    <point x="313.87" y="1.91" pressure="0.73"/>
  </stroke>
  <stroke id="157" atlas="0" sx="891" sy="297" w="96" h="45" x="185" y="184" layer="0" colour="#43110A" size="16.24">
    <point x="195.5" y="200.5" pressure="0.74"/>
    <point x="199.86" y="207.35" pressure="0.81"/>
    <point x="206.14" y="212.49" pressure="0.88"/>
    <point x="213.57" y="215.77" pressure="0.94"/>
    <point x="221.52" y="217.45" pressure="0.98"/>
    <point x="229.63" y="217.76" pressure="1.0"/>
    <point x="237.74" y="217.3" pressure="1.0"/>
    <point x="245.58" y="215.2" pressure="0.98"/>
    <point x="252.97" y="211.83" pressure="0.94"/>
    <point x="259.63" y="207.18" pressure="0.88"/>
    <point x="265.37" y="201.44" pressure="0.81"/>
    <point x="270.08" y="194.82" pressure="0.74"/>
  </stroke>
  <stroke id="158" atlas="0" sx="825" sy="297" w="35" h="46" x="75" y="155" layer="1" colour="#5B0904" size="8.12">
    <point x="103.5" y="194.5" pressure="0.74"/>
    <point x="100.65" y="191.61" pressure="0.82"/>
    <point x="97.81" y="188.71" pressure="0.9"/>
    <point x="95.02" y="185.75" pressure="0.95"/>
    <point x="92.31" y="182.74" pressure="0.99"/>
    <point x="89.78" y="179.56" pressure="1.0"/>
    <point x="87.43" y="176.25" pressure="0.99"/>
    <point x="85.34" y="172.77" pressure="0.95"/>
    <point x="83.54" y="169.13" pressure="0.9"/>
    <point x="81.95" y="165.39" pressure="0.82"/>
    <point x="80.69" y="161.53" pressure="0.74"/>
  </stroke>
  <stroke id="159" atlas="0" sx="1527" sy="424" w="10" h="13" x="0" y="216" layer="1" colour="#BB8A63" size="8.12">
    <point x="3.5" y="222.5" pressure="1.0"/>
  </stroke>
  <stroke id="160" atlas="0" sx="502" sy="297" w="24" h="49" x="87" y="153" layer="1" colour="#A1250F" size="8.12">
    <point x="104.5" y="159.5" pressure="0.74"/>
    <point x="101.59" y="162.34" pressure="0.82"/>
    <point x="98.96" y="165.42" pressure="0.9"/>
    <point x="96.87" y="168.91" pressure="0.95"/>
    <point x="95.26" y="172.63" pressure="0.99"/>
    <point x="94.13" y="176.53" pressure="1.0"/>
    <point x="93.33" y="180.51" pressure="0.99"/>
    <point x="93.2" y="184.57" pressure="0.95"/>
    <point x="93.66" y="188.6" pressure="0.9"/>
    <point x="94.67" y="192.54" pressure="0.82"/>
    <point x="96.14" y="196.32" pressure="0.74"/>
  </stroke>
  <stroke id="161" atlas="0" sx="312" sy="424" w="51" h="20" x="176" y="139" layer="1" colour="#754431" size="8.12">
    <point x="182.5" y="152.5" pressure="0.74"/>
    <point x="186.56" y="152.35" pressure="0.82"/>
    <point x="190.52" y="151.47" pressure="0.9"/>
    <point x="194.12" y="149.59" pressure="0.95"/>
    <point x="197.27" y="147.03" pressure="0.99"/>
    <point x="201.06" y="145.59" pressure="1.0"/>
    <point x="205.11" y="145.34" pressure="0.99"/>
    <point x="209.15" y="145.74" pressure="0.95"/>
    <point x="213.21" y="145.86" pressure="0.9"/>
    <point x="217.27" y="145.72" pressure="0.82"/>
    <point x="221.21" y="146.69" pressure="0.74"/>
  </stroke>
  <stroke id="162" atlas="0" sx="1641" sy="139" w="31" h="72" x="279" y="167" layer="1" colour="#A25327" size="8.12">
    <point x="303.5" y="173.5" pressure="0.73"/>
    <point x="300.61" y="176.35" pressure="0.78"/>
    <point x="298.76" y="179.97" pressure="0.83"/>
    <point x="296.91" y="183.58" pressure="0.88"/>
    <point x="294.53" y="186.87" pressure="0.92"/>
    <point x="293.3" y="190.74" pressure="0.96"/>
    <point x="291.71" y="194.48" pressure="0.98"/>
    <point x="290.8" y="198.43" pressure="0.99"/>
    <point x="288.71" y="201.91" pressure="1.0"/>
    <point x="287.57" y="205.81" pressure="0.99"/>
    <point x="286.32" y="209.67" pressure="0.98"/>
    <point x="285.34" y="213.61" pressure="0.96"/>
    <point x="285.38" y="217.67" pressure="0.92"/>
    <point x="285.61" y="221.72" pressure="0.88"/>
    <point x="286.24" y="225.73" pressure="0.83"/>
    <point x="287.93" y="229.43" pressure="0.78"/>
    <point x="289.81" y="233.02" pressure="0.73"/>
  </stroke>
  <stroke id="163" atlas="0" sx="1345" sy="297" w="43" h="43" x="248" y="94" layer="1" colour="#CF6338" size="8.12">
    <point x="254.5" y="100.5" pressure="0.74"/>
    <point x="256.59" y="103.98" pressure="0.81"/>
    <point x="258.7" y="107.45" pressure="0.88"/>
    <point x="260.85" y="110.89" pressure="0.94"/>
    <point x="263.04" y="114.31" pressure="0.98"/>
    <point x="265.55" y="117.51" pressure="1.0"/>
    <point x="268.3" y="120.49" pressure="1.0"/>
    <point x="271.0" y="123.52" pressure="0.98"/>
    <point x="274.48" y="125.62" pressure="0.94"/>
    <point x="278.26" y="127.1" pressure="0.88"/>
    <point x="281.86" y="128.98" pressure="0.81"/>
    <point x="285.39" y="130.98" pressure="0.74"/>
  </stroke>
  <stroke id="164" atlas="0" sx="1171" sy="424" w="16" h="16" x="0" y="219" layer="1" colour="#EDB785" size="8.12">
    <point x="9.5" y="225.5" pressure="0.85"/>
    <point x="5.68" y="226.87" pressure="1.0"/>
    <point x="2.03" y="228.64" pressure="0.85"/>
  </stroke>
  <stroke id="165" atlas="0" sx="372" sy="391" w="47" h="31" x="251" y="96" layer="1" colour="#D8774A" size="8.12">
    <point x="257.5" y="102.5" pressure="0.74"/>
    <point x="259.91" y="105.77" pressure="0.82"/>
    <point x="262.42" y="108.96" pressure="0.9"/>
    <point x="265.34" y="111.78" pressure="0.95"/>
    <point x="268.92" y="113.69" pressure="0.99"/>
    <point x="272.81" y="114.85" pressure="1.0"/>
    <point x="276.85" y="115.33" pressure="0.99"/>
    <point x="280.84" y="116.04" pressure="0.95"/>
    <point x="284.52" y="117.77" pressure="0.9"/>
    <point x="288.34" y="119.14" pressure="0.82"/>
    <point x="292.03" y="120.84" pressure="0.74"/>
  </stroke>
  <stroke id="166" atlas="0" sx="101" sy="391" w="63" h="32" x="0" y="44" layer="1" colour="#A45021" size="8.12">
    <point x="0.5" y="69.5" pressure="0.73"/>
    <point x="4.47" y="68.63" pressure="0.79"/>
    <point x="8.28" y="67.25" pressure="0.84"/>
    <point x="12.34" y="67.12" pressure="0.89"/>
    <point x="16.39" y="66.88" pressure="0.93"/>
    <point x="20.39" y="66.15" pressure="0.96"/>
    <point x="24.32" y="65.14" pressure="0.99"/>
    <point x="28.2" y="63.94" pressure="1.0"/>
    <point x="32.07" y="62.73" pressure="1.0"/>
    <point x="35.73" y="60.96" pressure="0.99"/>
    <point x="39.3" y="59.03" pressure="0.96"/>
    <point x="42.58" y="56.64" pressure="0.93"/>
    <point x="45.91" y="54.32" pressure="0.89"/>
    <point x="49.52" y="52.45" pressure="0.84"/>
    <point x="53.34" y="51.09" pressure="0.79"/>
    <point x="57.27" y="50.07" pressure="0.73"/>
  </stroke>
  <stroke id="167" atlas="0" sx="391" sy="297" w="24" h="51" x="25" y="134" layer="1" colour="#BA4F38" size="8.12">
    <point x="31.5" y="140.5" pressure="0.74"/>
    <point x="31.97" y="144.53" pressure="0.82"/>
    <point x="32.61" y="148.54" pressure="0.9"/>
    <point x="33.36" y="152.53" pressure="0.95"/>
    <point x="34.2" y="156.51" pressure="0.99"/>
    <point x="35.07" y="160.47" pressure="1.0"/>
    <point x="36.13" y="164.39" pressure="0.99"/>
    <point x="37.49" y="168.21" pressure="0.95"/>
    <point x="39.06" y="171.96" pressure="0.9"/>
    <point x="40.76" y="175.64" pressure="0.82"/>
    <point x="42.56" y="179.29" pressure="0.74"/>
  </stroke>
  <stroke id="168" atlas="0" sx="607" sy="229" w="33" h="64" x="109" y="118" layer="1" colour="#5B0E06" size="8.12">
    <point x="115.5" y="175.5" pressure="0.73"/>
    <point x="117.81" y="172.16" pressure="0.78"/>
    <point x="120.08" y="168.8" pressure="0.83"/>
    <point x="122.35" y="165.43" pressure="0.88"/>
    <point x="124.6" y="162.05" pressure="0.92"/>
    <point x="126.74" y="158.6" pressure="0.96"/>
    <point x="128.82" y="155.11" pressure="0.98"/>
    <point x="130.97" y="151.67" pressure="0.99"/>
    <point x="133.24" y="148.31" pressure="1.0"/>
    <point x="134.99" y="144.64" pressure="0.99"/>
    <point x="135.55" y="140.62" pressure="0.98"/>
    <point x="134.93" y="136.61" pressure="0.96"/>
    <point x="133.13" y="132.97" pressure="0.92"/>
    <point x="130.37" y="129.99" pressure="0.88"/>
    <point x="126.87" y="127.93" pressure="0.83"/>
    <point x="123.41" y="125.81" pressure="0.78"/>
    <point x="119.72" y="124.1" pressure="0.73"/>
  </stroke>
  <stroke id="169" atlas="0" sx="1785" sy="297" w="39" h="42" x="160" y="26" layer="1" colour="#FFD3AB" size="8.12">
    <point x="166.5" y="32.5" pressure="0.74"/>
    <point x="167.34" y="36.47" pressure="0.82"/>
    <point x="168.87" y="40.23" pressure="0.9"/>
    <point x="170.99" y="43.69" pressure="0.95"/>
    <point x="173.56" y="46.84" pressure="0.99"/>
    <point x="176.44" y="49.7" pressure="1.0"/>
    <point x="179.52" y="52.34" pressure="0.99"/>
    <point x="182.73" y="54.83" pressure="0.95"/>
    <point x="186.01" y="57.23" pressure="0.9"/>
    <point x="189.31" y="59.6" pressure="0.82"/>
    <point x="192.59" y="61.98" pressure="0.74"/>
  </stroke>
  <stroke id="170" atlas="0" sx="1776" sy="350" w="55" h="34" x="101" y="37" layer="1" colour="#BE824D" size="8.12">
    <point x="107.5" y="64.5" pressure="0.74"/>
    <point x="110.7" y="62.0" pressure="0.81"/>
    <point x="113.85" y="59.44" pressure="0.87"/>
    <point x="116.97" y="56.84" pressure="0.92"/>
    <point x="120.13" y="54.29" pressure="0.97"/>
    <point x="123.44" y="51.94" pressure="0.99"/>
    <point x="126.88" y="49.79" pressure="1.0"/>
    <point x="130.49" y="47.92" pressure="0.99"/>
    <point x="134.23" y="46.35" pressure="0.97"/>
    <point x="138.06" y="45.0" pressure="0.92"/>
    <point x="141.97" y="43.9" pressure="0.87"/>
    <point x="145.96" y="43.14" pressure="0.81"/>
    <point x="149.99" y="42.7" pressure="0.74"/>
  </stroke>
  <stroke id="171" atlas="0" sx="1188" sy="424" w="15" h="16" x="0" y="136" layer="1" colour="#C17D4D" size="8.12">
    <point x="8.5" y="142.5" pressure="0.85"/>
    <point x="4.64" y="143.77" pressure="1.0"/>
    <point x="1.22" y="145.95" pressure="0.85"/>
  </stroke>
  <stroke id="172" atlas="0" sx="420" sy="391" w="47" h="31" x="143" y="145" layer="1" colour="#1A0301" size="8.12">
    <point x="149.5" y="169.5" pressure="0.74"/>
    <point x="153.53" y="169.05" pressure="0.82"/>
    <point x="157.53" y="168.32" pressure="0.9"/>
    <point x="161.45" y="167.26" pressure="0.95"/>
    <point x="165.24" y="165.8" pressure="0.99"/>
    <point x="168.85" y="163.95" pressure="1.0"/>
    <point x="172.39" y="161.97" pressure="0.99"/>
    <point x="175.23" y="159.07" pressure="0.95"/>
    <point x="177.46" y="155.67" pressure="0.9"/>
    <point x="180.62" y="153.12" pressure="0.82"/>
    <point x="184.27" y="151.35" pressure="0.74"/>
  </stroke>
  <stroke id="173" atlas="0" sx="861" sy="297" w="29" h="46" x="164" y="29" layer="1" colour="#D1AF90" size="8.12">
    <point x="175.5" y="35.5" pressure="0.74"/>
    <point x="172.83" y="38.56" pressure="0.82"/>
    <point x="171.25" y="42.3" pressure="0.9"/>
    <point x="170.86" y="46.34" pressure="0.95"/>
    <point x="171.6" y="50.33" pressure="0.99"/>
    <point x="173.19" y="54.07" pressure="1.0"/>
    <point x="175.35" y="57.51" pressure="0.99"/>
    <point x="177.93" y="60.64" pressure="0.95"/>
    <point x="180.81" y="63.51" pressure="0.9"/>
    <point x="183.84" y="66.2" pressure="0.82"/>
    <point x="186.94" y="68.83" pressure="0.74"/>
  </stroke>
  <stroke id="174" atlas="0" sx="384" sy="229" w="41" h="65" x="31" y="88" layer="1" colour="#B42D10" size="8.12">
    <point x="65.5" y="94.5" pressure="0.73"/>
    <point x="63.59" y="98.08" pressure="0.79"/>
    <point x="61.34" y="101.46" pressure="0.84"/>
    <point x="59.6" y="105.13" pressure="0.89"/>
    <point x="58.64" y="109.08" pressure="0.93"/>
    <point x="56.77" y="112.68" pressure="0.96"/>
    <point x="55.86" y="116.64" pressure="0.99"/>
    <point x="54.44" y="120.44" pressure="1.0"/>
    <point x="52.83" y="124.17" pressure="1.0"/>
    <point x="51.03" y="127.81" pressure="0.99"/>
    <point x="49.0" y="131.32" pressure="0.96"/>
    <point x="46.33" y="134.39" pressure="0.93"/>
    <point x="42.98" y="136.67" pressure="0.89"/>
    <point x="40.25" y="139.68" pressure="0.84"/>
    <point x="38.25" y="143.21" pressure="0.79"/>
    <point x="36.86" y="147.03" pressure="0.73"/>
  </stroke>
  <stroke id="175" atlas="0" sx="1548" sy="391" w="51" h="24" x="150" y="51" layer="1" colour="#C16325" size="8.12">
    <point x="156.5" y="57.5" pressure="0.74"/>
    <point x="160.53" y="57.96" pressure="0.82"/>
    <point x="164.56" y="58.48" pressure="0.9"/>
    <point x="168.57" y="59.11" pressure="0.95"/>
    <point x="172.55" y="59.92" pressure="0.99"/>
    <point x="176.48" y="60.93" pressure="1.0"/>
    <point x="180.36" y="62.14" pressure="0.99"/>
    <point x="184.15" y="63.58" pressure="0.95"/>
    <point x="187.85" y="65.26" pressure="0.9"/>
    <point x="191.43" y="67.17" pressure="0.82"/>
    <point x="194.88" y="69.31" pressure="0.74"/>
  </stroke>
  <stroke id="176" atlas="0" sx="705" sy="424" w="52" h="18" x="141" y="51" layer="1" colour="#9E511E" size="8.12">
    <point x="147.5" y="57.5" pressure="0.74"/>
    <point x="151.55" y="57.22" pressure="0.82"/>
    <point x="155.61" y="57.03" pressure="0.9"/>
    <point x="159.67" y="56.98" pressure="0.95"/>
    <point x="163.72" y="57.12" pressure="0.99"/>
    <point x="167.77" y="57.43" pressure="1.0"/>
    <point x="171.79" y="57.99" pressure="0.99"/>
    <point x="175.77" y="58.8" pressure="0.95"/>
    <point x="179.69" y="59.87" pressure="0.9"/>
    <point x="183.53" y="61.19" pressure="0.82"/>
    <point x="187.27" y="62.76" pressure="0.74"/>
  </stroke>
  <stroke id="177" atlas="0" sx="1218" sy="229" w="25" h="58" x="9" y="107" layer="1" colour="#B07044" size="8.12">
    <point x="15.5" y="158.5" pressure="0.74"/>
    <point x="16.14" y="154.49" pressure="0.81"/>
    <point x="15.87" y="150.44" pressure="0.87"/>
    <point x="15.85" y="146.38" pressure="0.92"/>
    <point x="16.12" y="142.33" pressure="0.97"/>
    <point x="16.13" y="138.27" pressure="0.99"/>
    <point x="17.12" y="134.33" pressure="1.0"/>
    <point x="18.81" y="130.64" pressure="0.99"/>
    <point x="20.65" y="127.02" pressure="0.97"/>
    <point x="23.32" y="123.96" pressure="0.92"/>
    <point x="25.19" y="120.36" pressure="0.87"/>
    <point x="26.67" y="116.58" pressure="0.81"/>
    <point x="27.89" y="112.7" pressure="0.74"/>
  </stroke>
  <stroke id="178" atlas="0" sx="56" sy="424" w="52" h="22" x="107" y="37" layer="1" colour="#AB7749" size="8.12">
    <point x="113.5" y="52.5" pressure="0.74"/>
    <point x="117.35" y="51.22" pressure="0.82"/>
    <point x="121.15" y="49.78" pressure="0.9"/>
    <point x="124.94" y="48.32" pressure="0.95"/>
    <point x="128.74" y="46.9" pressure="0.99"/>
    <point x="132.61" y="45.68" pressure="1.0"/>
    <point x="136.56" y="44.73" pressure="0.99"/>
    <point x="140.55" y="43.97" pressure="0.95"/>
    <point x="144.57" y="43.44" pressure="0.9"/>
    <point x="148.63" y="43.19" pressure="0.82"/>
    <point x="152.68" y="43.11" pressure="0.74"/>
  </stroke>
  <stroke id="179" atlas="0" sx="1263" sy="391" w="50" h="25" x="168" y="179" layer="1" colour="#462017" size="8.12">
    <point x="211.5" y="185.5" pressure="0.74"/>
    <point x="207.47" y="185.02" pressure="0.82"/>
    <point x="203.42" y="185.33" pressure="0.9"/>
    <point x="199.42" y="186.03" pressure="0.95"/>
    <point x="195.73" y="187.71" pressure="0.99"/>
    <point x="192.21" y="189.74" pressure="1.0"/>
    <point x="189.25" y="192.52" pressure="0.99"/>
    <point x="186.11" y="195.09" pressure="0.95"/>
    <point x="182.43" y="196.81" pressure="0.9"/>
    <point x="178.42" y="197.46" pressure="0.82"/>
    <point x="174.37" y="197.76" pressure="0.74"/>
  </stroke>
  <stroke id="180" atlas="0" sx="1057" sy="297" w="36" h="45" x="230" y="59" layer="1" colour="#CE7C4C" size="8.12">
    <point x="259.5" y="97.5" pressure="0.74"/>
    <point x="257.58" y="93.92" pressure="0.82"/>
    <point x="255.67" y="90.34" pressure="0.9"/>
    <point x="253.41" y="86.97" pressure="0.95"/>
    <point x="250.91" y="83.77" pressure="0.99"/>
    <point x="248.51" y="80.5" pressure="1.0"/>
    <point x="246.17" y="77.17" pressure="0.99"/>
    <point x="243.76" y="73.91" pressure="0.95"/>
    <point x="241.21" y="70.75" pressure="0.9"/>
    <point x="238.43" y="67.79" pressure="0.82"/>
    <point x="235.78" y="64.72" pressure="0.74"/>
  </stroke>
  <stroke id="181" atlas="0" sx="111" sy="297" w="18" h="52" x="42" y="126" layer="1" colour="#A7240B" size="8.12">
    <point x="50.5" y="171.5" pressure="0.74"/>
    <point x="49.59" y="167.54" pressure="0.82"/>
    <point x="48.79" y="163.56" pressure="0.9"/>
    <point x="48.67" y="159.5" pressure="0.95"/>
    <point x="49.39" y="155.51" pressure="0.99"/>
    <point x="49.36" y="151.45" pressure="1.0"/>
    <point x="50.54" y="147.56" pressure="0.99"/>
    <point x="50.51" y="143.5" pressure="0.95"/>
    <point x="51.09" y="139.49" pressure="0.9"/>
    <point x="52.8" y="135.8" pressure="0.82"/>
    <point x="53.66" y="131.83" pressure="0.74"/>
  </stroke>
  <stroke id="182" atlas="0" sx="681" sy="391" w="49" h="29" x="170" y="173" layer="1" colour="#45160C" size="8.12">
    <point x="212.5" y="179.5" pressure="0.74"/>
    <point x="208.52" y="180.28" pressure="0.82"/>
    <point x="204.67" y="181.58" pressure="0.9"/>
    <point x="200.94" y="183.19" pressure="0.95"/>
    <point x="197.32" y="185.02" pressure="0.99"/>
    <point x="193.79" y="187.02" pressure="1.0"/>
    <point x="190.46" y="189.36" pressure="0.99"/>
    <point x="187.66" y="192.3" pressure="0.95"/>
    <point x="184.3" y="194.57" pressure="0.9"/>
    <point x="180.46" y="195.89" pressure="0.82"/>
    <point x="176.41" y="196.08" pressure="0.74"/>
  </stroke>
  <stroke id="183" atlas="0" sx="1967" sy="229" w="22" h="53" x="262" y="182" layer="1" colour="#A76236" size="8.12">
    <point x="271.5" y="228.5" pressure="0.74"/>
    <point x="272.97" y="224.71" pressure="0.81"/>
    <point x="274.05" y="220.8" pressure="0.88"/>
    <point x="275.07" y="216.87" pressure="0.94"/>
    <point x="276.45" y="213.05" pressure="0.98"/>
    <point x="277.42" y="209.11" pressure="1.0"/>
    <point x="277.85" y="205.07" pressure="1.0"/>
    <point x="277.36" y="201.04" pressure="0.98"/>
    <point x="275.64" y="197.37" pressure="0.94"/>
    <point x="272.89" y="194.38" pressure="0.88"/>
    <point x="271.16" y="190.7" pressure="0.81"/>
    <point x="268.44" y="187.69" pressure="0.74"/>
  </stroke>
  <stroke id="184" atlas="0" sx="1215" sy="139" w="19" h="75" x="251" y="24" layer="1" colour="#B96A3A" size="8.12">
    <point x="263.5" y="92.5" pressure="0.73"/>
    <point x="261.95" y="88.75" pressure="0.78"/>
    <point x="260.15" y="85.11" pressure="0.83"/>
    <point x="259.43" y="81.11" pressure="0.88"/>
    <point x="259.01" y="77.07" pressure="0.92"/>
    <point x="258.41" y="73.06" pressure="0.96"/>
    <point x="257.51" y="69.1" pressure="0.98"/>
    <point x="257.23" y="65.05" pressure="0.99"/>
    <point x="257.38" y="60.99" pressure="1.0"/>
    <point x="257.33" y="56.93" pressure="0.99"/>
    <point x="258.2" y="52.97" pressure="0.98"/>
    <point x="257.81" y="48.92" pressure="0.96"/>
    <point x="258.69" y="44.96" pressure="0.92"/>
    <point x="260.64" y="41.4" pressure="0.88"/>
    <point x="261.57" y="37.45" pressure="0.83"/>
    <point x="262.73" y="33.56" pressure="0.78"/>
    <point x="264.28" y="29.81" pressure="0.73"/>
  </stroke>
  <stroke id="185" atlas="0" sx="1131" sy="297" w="21" h="44" x="285" y="196" layer="1" colour="#8D4C25" size="8.12">
    <point x="299.5" y="202.5" pressure="0.75"/>
    <point x="298.07" y="206.3" pressure="0.84"/>
    <point x="296.61" y="210.09" pressure="0.91"/>
    <point x="296.43" y="214.14" pressure="0.97"/>
    <point x="295.92" y="218.17" pressure="1.0"/>
    <point x="295.63" y="222.22" pressure="1.0"/>
    <point x="294.95" y="226.23" pressure="0.97"/>
    <point x="293.87" y="230.14" pressure="0.91"/>
    <point x="292.47" y="233.95" pressure="0.84"/>
    <point x="291.18" y="237.8" pressure="0.75"/>
  </stroke>
  <stroke id="186" atlas="0" sx="865" sy="424" w="52" h="17" x="0" y="223" layer="1" colour="#FAD6B0" size="8.12">
    <point x="45.5" y="237.5" pressure="0.74"/>
    <point x="41.86" y="235.7" pressure="0.82"/>
    <point x="38.02" y="234.39" pressure="0.9"/>
    <point x="34.1" y="233.34" pressure="0.95"/>
    <point x="30.13" y="232.49" pressure="0.99"/>
    <point x="26.12" y="231.85" pressure="1.0"/>
    <point x="22.19" y="230.8" pressure="0.99"/>
    <point x="18.14" y="231.04" pressure="0.95"/>
    <point x="14.09" y="230.81" pressure="0.9"/>
    <point x="10.07" y="230.23" pressure="0.82"/>
    <point x="6.22" y="228.95" pressure="0.74"/>
  </stroke>
  <stroke id="187" atlas="0" sx="1700" sy="391" w="58" h="23" x="151" y="133" layer="1" colour="#580B05" size="8.12">
    <point x="157.5" y="149.5" pressure="0.74"/>
    <point x="161.56" y="149.35" pressure="0.81"/>
    <point x="165.61" y="149.15" pressure="0.87"/>
    <point x="169.62" y="149.8" pressure="0.92"/>
    <point x="173.65" y="149.29" pressure="0.97"/>
    <point x="177.32" y="147.55" pressure="0.99"/>
    <point x="180.33" y="144.83" pressure="1.0"/>
    <point x="183.8" y="142.72" pressure="0.99"/>
    <point x="187.58" y="141.24" pressure="0.97"/>
    <point x="191.41" y="139.89" pressure="0.92"/>
    <point x="195.45" y="139.48" pressure="0.87"/>
    <point x="199.44" y="140.19" pressure="0.81"/>
    <point x="203.03" y="142.09" pressure="0.74"/>
  </stroke>
  <stroke id="188" atlas="0" sx="568" sy="424" w="52" h="19" x="122" y="185" layer="1" colour="#170401" size="8.12">
    <point x="167.5" y="197.5" pressure="0.74"/>
    <point x="164.08" y="195.32" pressure="0.82"/>
    <point x="160.35" y="193.7" pressure="0.9"/>
    <point x="156.41" y="192.72" pressure="0.95"/>
    <point x="152.38" y="192.25" pressure="0.99"/>
    <point x="148.34" y="191.84" pressure="1.0"/>
    <point x="144.31" y="191.37" pressure="0.99"/>
    <point x="140.25" y="191.19" pressure="0.95"/>
    <point x="136.19" y="191.18" pressure="0.9"/>
    <point x="132.13" y="191.08" pressure="0.82"/>
    <point x="128.08" y="190.96" pressure="0.74"/>
  </stroke>
  <stroke id="189" atlas="0" sx="468" sy="391" w="35" h="31" x="0" y="204" layer="1" colour="#D8A576" size="8.12">
    <point x="28.5" y="210.5" pressure="0.75"/>
    <point x="25.82" y="213.55" pressure="0.85"/>
    <point x="22.97" y="216.44" pressure="0.93"/>
    <point x="19.42" y="218.42" pressure="0.98"/>
    <point x="15.73" y="220.11" pressure="1.0"/>
    <point x="12.28" y="222.25" pressure="0.98"/>
    <point x="9.06" y="224.72" pressure="0.93"/>
    <point x="5.64" y="226.92" pressure="0.85"/>
    <point x="2.35" y="229.29" pressure="0.75"/>
  </stroke>
  <stroke id="190" atlas="0" sx="1314" sy="391" w="47" h="25" x="18" y="193" layer="1" colour="#D99E6D" size="8.12">
    <point x="24.5" y="206.5" pressure="0.74"/>
    <point x="27.51" y="203.78" pressure="0.82"/>
    <point x="30.59" y="201.13" pressure="0.9"/>
    <point x="34.34" y="199.57" pressure="0.95"/>
    <point x="38.39" y="199.25" pressure="0.99"/>
    <point x="42.37" y="200.04" pressure="1.0"/>
    <point x="46.09" y="201.66" pressure="0.99"/>
    <point x="49.41" y="204.0" pressure="0.95"/>
    <point x="52.42" y="206.72" pressure="0.9"/>
    <point x="55.54" y="209.32" pressure="0.82"/>
    <point x="58.84" y="211.69" pressure="0.74"/>
  </stroke>
  <stroke id="191" atlas="0" sx="341" sy="229" w="42" h="65" x="15" y="175" layer="1" colour="#E1BB96" size="8.12">
    <point x="50.5" y="238.5" pressure="0.73"/>
    <point x="48.35" y="235.05" pressure="0.78"/>
    <point x="46.34" y="231.53" pressure="0.83"/>
    <point x="44.77" y="227.78" pressure="0.88"/>
    <point x="42.81" y="224.23" pressure="0.92"/>
    <point x="41.86" y="220.28" pressure="0.96"/>
    <point x="40.06" y="216.64" pressure="0.98"/>
    <point x="37.93" y="213.19" pressure="0.99"/>
    <point x="36.33" y="209.45" pressure="1.0"/>
    <point x="34.66" y="205.76" pressure="0.99"/>
    <point x="32.74" y="202.18" pressure="0.98"/>
    <point x="30.61" y="198.72" pressure="0.96"/>
    <point x="28.85" y="195.06" pressure="0.92"/>
    <point x="27.27" y="191.32" pressure="0.88"/>
    <point x="25.32" y="187.76" pressure="0.83"/>
    <point x="22.87" y="184.52" pressure="0.78"/>
    <point x="20.78" y="181.04" pressure="0.73"/>
  </stroke>
  <stroke id="192" atlas="0" sx="622" sy="391" w="58" h="29" x="90" y="92" layer="1" colour="#FBCE99" size="8.12">
    <point x="141.5" y="114.5" pressure="0.74"/>
    <point x="137.56" y="113.5" pressure="0.81"/>
    <point x="133.64" y="112.45" pressure="0.87"/>
    <point x="129.74" y="111.33" pressure="0.92"/>
    <point x="125.86" y="110.12" pressure="0.97"/>
    <point x="122.03" y="108.78" pressure="0.99"/>
    <point x="118.26" y="107.28" pressure="1.0"/>
    <point x="114.54" y="105.64" pressure="0.99"/>
    <point x="110.91" y="103.84" pressure="0.97"/>
    <point x="107.32" y="101.95" pressure="0.92"/>
    <point x="103.35" y="101.09" pressure="0.87"/>
    <point x="99.53" y="99.7" pressure="0.81"/>
    <point x="95.91" y="97.86" pressure="0.74"/>
  </stroke>
  <stroke id="193" atlas="0" sx="700" sy="297" w="34" h="47" x="77" y="163" layer="1" colour="#680E05" size="8.12">
    <point x="104.5" y="203.5" pressure="0.74"/>
    <point x="102.93" y="199.76" pressure="0.82"/>
    <point x="101.04" y="196.16" pressure="0.9"/>
    <point x="98.89" y="192.72" pressure="0.95"/>
    <point x="96.53" y="189.41" pressure="0.99"/>
    <point x="94.1" y="186.16" pressure="1.0"/>
    <point x="91.65" y="182.93" pressure="0.99"/>
    <point x="89.33" y="179.59" pressure="0.95"/>
    <point x="87.14" y="176.17" pressure="0.9"/>
    <point x="85.18" y="172.62" pressure="0.82"/>
    <point x="83.48" y="168.93" pressure="0.74"/>
  </stroke>
  <stroke id="194" atlas="0" sx="507" sy="424" w="60" h="19" x="111" y="89" layer="1" colour="#EC983A" size="8.12">
    <point x="164.5" y="97.5" pressure="0.74"/>
    <point x="160.74" y="95.98" pressure="0.81"/>
    <point x="156.71" y="95.49" pressure="0.87"/>
    <point x="152.65" y="95.27" pressure="0.92"/>
    <point x="148.6" y="95.45" pressure="0.97"/>
    <point x="144.69" y="96.56" pressure="0.99"/>
    <point x="140.75" y="97.54" pressure="1.0"/>
    <point x="136.95" y="98.97" pressure="0.99"/>
    <point x="133.22" y="100.58" pressure="0.97"/>
    <point x="129.34" y="101.75" pressure="0.92"/>
    <point x="125.29" y="102.03" pressure="0.87"/>
    <point x="121.23" y="101.78" pressure="0.81"/>
    <point x="117.24" y="101.06" pressure="0.74"/>
  </stroke>
  <stroke id="195" atlas="0" sx="416" sy="297" w="48" h="50" x="136" y="155" layer="1" colour="#380503" size="8.12">
    <point x="142.5" y="198.5" pressure="0.73"/>
    <point x="145.18" y="195.45" pressure="0.8"/>
    <point x="147.73" y="192.29" pressure="0.86"/>
    <point x="150.93" y="189.8" pressure="0.91"/>
    <point x="154.55" y="187.96" pressure="0.95"/>
    <point x="157.97" y="185.76" pressure="0.98"/>
    <point x="160.74" y="182.8" pressure="1.0"/>
    <point x="162.98" y="179.41" pressure="1.0"/>
    <point x="164.55" y="175.67" pressure="0.98"/>
    <point x="167.09" y="172.5" pressure="0.95"/>
    <point x="169.95" y="169.62" pressure="0.91"/>
    <point x="173.07" y="167.03" pressure="0.86"/>
    <point x="175.71" y="163.93" pressure="0.8"/>
    <point x="178.09" y="160.65" pressure="0.73"/>
  </stroke>
  <stroke id="196" atlas="0" sx="1069" sy="424" w="26" h="16" x="294" y="52" layer="1" colour="#B57146" size="8.12">
    <point x="300.5" y="61.5" pressure="0.79"/>
    <point x="304.14" y="59.7" pressure="0.94"/>
    <point x="308.05" y="58.62" pressure="1.0"/>
    <point x="312.11" y="58.71" pressure="0.94"/>
    <point x="315.97" y="59.99" pressure="0.79"/>
  </stroke>
  <stroke id="197" atlas="0" sx="1759" sy="391" w="48" h="23" x="15" y="217" layer="1" colour="#E5BF99" size="8.12">
    <point x="21.5" y="238.5" pressure="0.74"/>
    <point x="24.75" y="236.07" pressure="0.82"/>
    <point x="27.16" y="232.8" pressure="0.9"/>
    <point x="30.32" y="230.26" pressure="0.95"/>
    <point x="33.9" y="228.34" pressure="0.99"/>
    <point x="37.87" y="227.46" pressure="1.0"/>
    <point x="41.84" y="226.64" pressure="0.99"/>
    <point x="45.47" y="224.81" pressure="0.95"/>
    <point x="49.39" y="223.76" pressure="0.9"/>
    <point x="53.45" y="223.82" pressure="0.82"/>
    <point x="57.42" y="224.69" pressure="0.74"/>
  </stroke>
  <stroke id="198" atlas="0" sx="758" sy="424" w="52" h="18" x="104" y="154" layer="1" colour="#3D0703" size="8.12">
    <point x="149.5" y="165.5" pressure="0.74"/>
    <point x="145.73" y="163.99" pressure="0.82"/>
    <point x="141.85" y="162.81" pressure="0.9"/>
    <point x="137.84" y="162.18" pressure="0.95"/>
    <point x="133.79" y="161.87" pressure="0.99"/>
    <point x="129.73" y="161.96" pressure="1.0"/>
    <point x="125.79" y="160.96" pressure="0.99"/>
    <point x="121.74" y="161.15" pressure="0.95"/>
    <point x="117.84" y="162.26" pressure="0.9"/>
    <point x="113.94" y="163.39" pressure="0.82"/>
    <point x="110.09" y="164.69" pressure="0.74"/>
  </stroke>
  <stroke id="199" atlas="0" sx="323" sy="391" w="48" h="31" x="260" y="127" layer="1" colour="#C14B21" size="8.12">
    <point x="266.5" y="151.5" pressure="0.74"/>
    <point x="269.87" y="149.24" pressure="0.82"/>
    <point x="273.72" y="147.93" pressure="0.9"/>
    <point x="277.68" y="147.05" pressure="0.95"/>
    <point x="281.47" y="145.59" pressure="0.99"/>
    <point x="284.92" y="143.46" pressure="1.0"/>
    <point x="287.69" y="140.49" pressure="0.99"/>
    <point x="290.78" y="137.86" pressure="0.95"/>
    <point x="294.06" y="135.46" pressure="0.9"/>
    <point x="297.86" y="134.04" pressure="0.82"/>
    <point x="301.85" y="133.27" pressure="0.74"/>
  </stroke>
  <stroke id="200" atlas="0" sx="1094" sy="297" w="36" h="45" x="212" y="37" layer="1" colour="#CD7B4C" size="8.12">
    <point x="241.5" y="75.5" pressure="0.74"/>
    <point x="238.87" y="72.41" pressure="0.82"/>
    <point x="236.19" y="69.36" pressure="0.9"/>
    <point x="233.49" y="66.32" pressure="0.95"/>
    <point x="230.81" y="63.28" pressure="0.99"/>
    <point x="228.68" y="59.82" pressure="1.0"/>
    <point x="227.14" y="56.06" pressure="0.99"/>
    <point x="225.8" y="52.23" pressure="0.95"/>
    <point x="223.86" y="48.66" pressure="0.9"/>
    <point x="221.43" y="45.41" pressure="0.82"/>
    <point x="218.45" y="42.66" pressure="0.74"/>
  </stroke>
  <stroke id="201" atlas="0" sx="1651" sy="424" w="16" h="11" x="0" y="133" layer="2" colour="#B06C40" size="4.06">
    <point x="11.5" y="139.5" pressure="0.78"/>
    <point x="9.57" y="138.88" pressure="0.91"/>
    <point x="7.55" y="138.61" pressure="0.99"/>
    <point x="5.57" y="138.18" pressure="0.99"/>
    <point x="3.54" y="138.12" pressure="0.91"/>
    <point x="1.6" y="137.52" pressure="0.78"/>
  </stroke>
  <stroke id="202" atlas="0" sx="1133" sy="391" w="16" h="27" x="15" y="183" layer="2" colour="#B0825C" size="4.06">
    <point x="19.5" y="205.5" pressure="0.74"/>
    <point x="19.8" y="203.49" pressure="0.82"/>
    <point x="20.5" y="201.58" pressure="0.9"/>
    <point x="20.72" y="199.57" pressure="0.95"/>
    <point x="20.94" y="197.55" pressure="0.99"/>
    <point x="21.39" y="195.57" pressure="1.0"/>
    <point x="21.98" y="193.63" pressure="0.99"/>
    <point x="22.71" y="191.73" pressure="0.95"/>
    <point x="23.72" y="189.97" pressure="0.9"/>
    <point x="25.2" y="188.58" pressure="0.82"/>
    <point x="26.34" y="186.9" pressure="0.74"/>
  </stroke>
  <stroke id="203" atlas="0" sx="621" sy="424" w="29" h="19" x="172" y="73" layer="2" colour="#CF6A21" size="4.06">
    <point x="196.5" y="87.5" pressure="0.74"/>
    <point x="194.81" y="86.37" pressure="0.81"/>
    <point x="193.09" y="85.29" pressure="0.88"/>
    <point x="191.32" y="84.3" pressure="0.94"/>
    <point x="189.46" y="83.49" pressure="0.98"/>
    <point x="187.55" y="82.8" pressure="1.0"/>
    <point x="185.64" y="82.11" pressure="1.0"/>
    <point x="183.76" y="81.35" pressure="0.98"/>
    <point x="181.94" y="80.46" pressure="0.94"/>
    <point x="180.16" y="79.48" pressure="0.88"/>
    <point x="178.42" y="78.43" pressure="0.81"/>
    <point x="176.69" y="77.36" pressure="0.74"/>
  </stroke>
  <stroke id="204" atlas="0" sx="1454" sy="391" w="20" h="25" x="60" y="99" layer="2" colour="#95270E" size="4.06">
    <point x="75.5" y="103.5" pressure="0.74"/>
    <point x="75.39" y="105.53" pressure="0.82"/>
    <point x="74.67" y="107.42" pressure="0.9"/>
    <point x="73.72" y="109.22" pressure="0.95"/>
    <point x="72.54" y="110.87" pressure="0.99"/>
    <point x="71.39" y="112.55" pressure="1.0"/>
    <point x="70.2" y="114.19" pressure="0.99"/>
    <point x="68.92" y="115.76" pressure="0.95"/>
    <point x="67.55" y="117.26" pressure="0.9"/>
    <point x="66.14" y="118.72" pressure="0.82"/>
    <point x="64.73" y="120.19" pressure="0.74"/>
  </stroke>
  <stroke id="205" atlas="0" sx="1847" sy="424" w="9" h="5" x="256" y="235" layer="2" colour="#B4663A" size="4.06">
    <point x="260.5" y="239.5" pressure="1.0"/>
  </stroke>
  <stroke id="206" atlas="0" sx="1824" sy="424" w="10" h="6" x="162" y="234" layer="2" colour="#010000" size="4.06">
    <point x="166.5" y="238.5" pressure="0.91"/>
    <point x="168.04" y="239.83" pressure="0.91"/>
  </stroke>
  <stroke id="207" atlas="0" sx="1662" sy="350" w="27" h="35" x="230" y="6" layer="2" colour="#CF6F38" size="4.06">
    <point x="234.5" y="36.5" pressure="0.73"/>
    <point x="236.2" y="35.39" pressure="0.78"/>
    <point x="237.81" y="34.15" pressure="0.83"/>
    <point x="239.39" y="32.88" pressure="0.88"/>
    <point x="240.69" y="31.32" pressure="0.92"/>
    <point x="241.76" y="29.59" pressure="0.96"/>
    <point x="242.8" y="27.86" pressure="0.98"/>
    <point x="243.78" y="26.07" pressure="0.99"/>
    <point x="244.83" y="24.34" pressure="1.0"/>
    <point x="245.94" y="22.64" pressure="0.99"/>
    <point x="247.22" y="21.06" pressure="0.98"/>
    <point x="248.65" y="19.62" pressure="0.96"/>
    <point x="249.87" y="18.0" pressure="0.92"/>
    <point x="250.66" y="16.13" pressure="0.88"/>
    <point x="251.5" y="14.28" pressure="0.83"/>
    <point x="252.51" y="12.52" pressure="0.78"/>
    <point x="253.21" y="10.62" pressure="0.73"/>
  </stroke>
  <stroke id="208" atlas="0" sx="364" sy="424" w="25" h="20" x="232" y="219" layer="2" colour="#693A20" size="4.06">
    <point x="252.5" y="223.5" pressure="0.74"/>
    <point x="250.48" y="223.65" pressure="0.82"/>
    <point x="248.51" y="224.17" pressure="0.9"/>
    <point x="246.68" y="225.04" pressure="0.95"/>
    <point x="244.97" y="226.14" pressure="0.99"/>
    <point x="243.41" y="227.44" pressure="1.0"/>
    <point x="241.96" y="228.85" pressure="0.99"/>
    <point x="240.49" y="230.26" pressure="0.95"/>
    <point x="239.07" y="231.7" pressure="0.9"/>
    <point x="237.75" y="233.25" pressure="0.82"/>
    <point x="236.42" y="234.78" pressure="0.74"/>
  </stroke>
  <stroke id="209" atlas="0" sx="1087" sy="391" w="23" h="27" x="288" y="166" layer="2" colour="#B95F2E" size="4.06">
    <point x="306.5" y="170.5" pressure="0.74"/>
    <point x="304.82" y="171.64" pressure="0.81"/>
    <point x="303.1" y="172.72" pressure="0.87"/>
    <point x="301.32" y="173.68" pressure="0.92"/>
    <point x="299.56" y="174.7" pressure="0.97"/>
    <point x="298.14" y="176.15" pressure="0.99"/>
    <point x="297.22" y="177.96" pressure="1.0"/>
    <point x="296.63" y="179.91" pressure="0.99"/>
    <point x="296.11" y="181.87" pressure="0.97"/>
    <point x="295.14" y="183.65" pressure="0.92"/>
    <point x="293.84" y="185.21" pressure="0.87"/>
    <point x="293.04" y="187.07" pressure="0.81"/>
    <point x="292.42" y="189.0" pressure="0.74"/>
  </stroke>
  <stroke id="210" atlas="0" sx="1988" sy="391" w="16" h="23" x="1" y="217" layer="2" colour="#DFB58A" size="4.06">
    <point x="5.5" y="239.5" pressure="0.74"/>
    <point x="5.92" y="237.51" pressure="0.82"/>
    <point x="6.31" y="235.52" pressure="0.9"/>
    <point x="6.82" y="233.56" pressure="0.95"/>
    <point x="6.97" y="231.53" pressure="0.99"/>
    <point x="7.11" y="229.51" pressure="1.0"/>
    <point x="7.48" y="227.51" pressure="0.99"/>
    <point x="8.21" y="225.62" pressure="0.95"/>
    <point x="9.41" y="223.98" pressure="0.9"/>
    <point x="10.91" y="222.61" pressure="0.82"/>
    <point x="12.42" y="221.26" pressure="0.74"/>
  </stroke>
  <stroke id="211" atlas="0" sx="1238" sy="391" w="24" h="26" x="67" y="79" layer="2" colour="#BD3011" size="4.06">
    <point x="71.5" y="100.5" pressure="0.74"/>
    <point x="73.48" y="100.04" pressure="0.81"/>
    <point x="75.21" y="98.98" pressure="0.87"/>
    <point x="76.73" y="97.63" pressure="0.92"/>
    <point x="78.45" y="96.55" pressure="0.97"/>
    <point x="80.32" y="95.76" pressure="0.99"/>
    <point x="81.88" y="94.46" pressure="1.0"/>
    <point x="83.15" y="92.88" pressure="0.99"/>
    <point x="84.1" y="91.09" pressure="0.97"/>
    <point x="84.89" y="89.21" pressure="0.92"/>
    <point x="85.97" y="87.5" pressure="0.87"/>
    <point x="86.71" y="85.61" pressure="0.81"/>
    <point x="87.13" y="83.62" pressure="0.74"/>
  </stroke>
  <stroke id="212" atlas="0" sx="1776" sy="424" w="5" h="9" x="0" y="9" layer="2" colour="#1B1009" size="4.06">
    <point x="0.5" y="13.5" pressure="1.0"/>
  </stroke>
  <stroke id="213" atlas="0" sx="1111" sy="391" w="21" h="27" x="58" y="101" layer="2" colour="#A62B10" size="4.06">
    <point x="74.5" y="105.5" pressure="0.74"/>
    <point x="74.19" y="107.51" pressure="0.81"/>
    <point x="73.55" y="109.43" pressure="0.88"/>
    <point x="72.59" y="111.22" pressure="0.94"/>
    <point x="71.63" y="113.01" pressure="0.98"/>
    <point x="70.51" y="114.7" pressure="1.0"/>
    <point x="69.28" y="116.32" pressure="1.0"/>
    <point x="67.94" y="117.84" pressure="0.98"/>
    <point x="66.55" y="119.32" pressure="0.94"/>
    <point x="65.15" y="120.79" pressure="0.88"/>
    <point x="63.69" y="122.21" pressure="0.81"/>
    <point x="62.26" y="123.65" pressure="0.74"/>
  </stroke>
  <stroke id="214" atlas="0" sx="1362" sy="391" w="34" h="25" x="143" y="12" layer="2" colour="#FFD2AD" size="4.06">
    <point x="172.5" y="32.5" pressure="0.73"/>
    <point x="171.54" y="30.71" pressure="0.78"/>
    <point x="170.43" y="29.01" pressure="0.83"/>
    <point x="169.53" y="27.19" pressure="0.88"/>
    <point x="168.55" y="25.41" pressure="0.92"/>
    <point x="167.32" y="23.8" pressure="0.96"/>
    <point x="165.85" y="22.4" pressure="0.98"/>
    <point x="164.22" y="21.19" pressure="0.99"/>
    <point x="162.48" y="20.15" pressure="1.0"/>
    <point x="160.65" y="19.26" pressure="0.99"/>
    <point x="158.77" y="18.51" pressure="0.98"/>
    <point x="156.83" y="17.89" pressure="0.96"/>
    <point x="154.87" y="17.38" pressure="0.92"/>
    <point x="152.88" y="16.98" pressure="0.88"/>
    <point x="150.87" y="16.66" pressure="0.83"/>
    <point x="148.86" y="16.43" pressure="0.78"/>
    <point x="146.83" y="16.27" pressure="0.73"/>
  </stroke>
  <stroke id="215" atlas="0" sx="1857" sy="424" w="9" h="5" x="23" y="235" layer="2" colour="#F3CBA3" size="4.06">
    <point x="27.5" y="239.5" pressure="1.0"/>
  </stroke>
  <stroke id="216" atlas="0" sx="1418" sy="350" w="26" h="36" x="86" y="169" layer="2" colour="#230402" size="4.06">
    <point x="107.5" y="200.5" pressure="0.73"/>
    <point x="106.91" y="198.56" pressure="0.78"/>
    <point x="106.17" y="196.67" pressure="0.83"/>
    <point x="105.36" y="194.81" pressure="0.88"/>
    <point x="104.32" y="193.06" pressure="0.92"/>
    <point x="103.16" y="191.4" pressure="0.96"/>
    <point x="101.94" y="189.77" pressure="0.98"/>
    <point x="100.7" y="188.17" pressure="0.99"/>
    <point x="99.46" y="186.56" pressure="1.0"/>
    <point x="98.26" y="184.92" pressure="0.99"/>
    <point x="97.01" y="183.32" pressure="0.98"/>
    <point x="95.74" y="181.74" pressure="0.96"/>
    <point x="94.56" y="180.09" pressure="0.92"/>
    <point x="93.41" y="178.42" pressure="0.88"/>
    <point x="92.3" y="176.72" pressure="0.83"/>
    <point x="91.27" y="174.97" pressure="0.78"/>
    <point x="90.38" y="173.14" pressure="0.73"/>
  </stroke>
  <stroke id="217" atlas="0" sx="752" sy="350" w="23" h="37" x="51" y="155" layer="2" colour="#A61F08" size="4.06">
    <point x="69.5" y="187.5" pressure="0.73"/>
    <point x="68.09" y="186.04" pressure="0.78"/>
    <point x="66.71" y="184.55" pressure="0.83"/>
    <point x="65.41" y="182.99" pressure="0.88"/>
    <point x="64.28" y="181.3" pressure="0.92"/>
    <point x="63.27" y="179.54" pressure="0.96"/>
    <point x="62.08" y="177.9" pressure="0.98"/>
    <point x="60.8" y="176.33" pressure="0.99"/>
    <point x="59.69" y="174.62" pressure="1.0"/>
    <point x="58.86" y="172.77" pressure="0.99"/>
    <point x="58.19" y="170.85" pressure="0.98"/>
    <point x="57.5" y="168.95" pressure="0.96"/>
    <point x="57.14" y="166.95" pressure="0.92"/>
    <point x="56.95" y="164.93" pressure="0.88"/>
    <point x="56.45" y="162.96" pressure="0.83"/>
    <point x="55.91" y="161.0" pressure="0.78"/>
    <point x="55.63" y="158.99" pressure="0.73"/>
  </stroke>
  <stroke id="218" atlas="0" sx="1271" sy="424" w="24" h="15" x="145" y="225" layer="2" colour="#000000" size="4.06">
    <point x="164.5" y="239.5" pressure="0.74"/>
    <point x="164.11" y="237.51" pressure="0.82"/>
    <point x="163.39" y="235.61" pressure="0.9"/>
    <point x="162.14" y="234.01" pressure="0.95"/>
    <point x="160.55" y="232.75" pressure="0.99"/>
    <point x="158.77" y="231.78" pressure="1.0"/>
    <point x="156.87" y="231.04" pressure="0.99"/>
    <point x="154.92" y="230.5" pressure="0.95"/>
    <point x="152.93" y="230.1" pressure="0.9"/>
    <point x="150.92" y="229.82" pressure="0.82"/>
    <point x="148.89" y="229.69" pressure="0.74"/>
  </stroke>
  <stroke id="219" atlas="0" sx="227" sy="424" w="38" h="21" x="23" y="17" layer="2" colour="#D25A21" size="4.06">
    <point x="56.5" y="21.5" pressure="0.73"/>
    <point x="54.59" y="22.19" pressure="0.78"/>
    <point x="52.72" y="22.97" pressure="0.83"/>
    <point x="50.89" y="23.86" pressure="0.88"/>
    <point x="48.91" y="24.3" pressure="0.92"/>
    <point x="46.89" y="24.13" pressure="0.96"/>
    <point x="44.87" y="24.38" pressure="0.98"/>
    <point x="42.93" y="24.97" pressure="0.99"/>
    <point x="41.06" y="25.75" pressure="1.0"/>
    <point x="39.22" y="26.61" pressure="0.99"/>
    <point x="37.39" y="27.49" pressure="0.98"/>
    <point x="35.63" y="28.5" pressure="0.96"/>
    <point x="33.94" y="29.63" pressure="0.92"/>
    <point x="32.25" y="30.75" pressure="0.88"/>
    <point x="30.49" y="31.76" pressure="0.83"/>
    <point x="28.74" y="32.79" pressure="0.78"/>
    <point x="27.05" y="33.93" pressure="0.73"/>
  </stroke>
  <stroke id="220" atlas="0" sx="1533" sy="391" w="14" h="25" x="161" y="28" layer="2" colour="#EDC4A0" size="4.06">
    <point x="170.5" y="32.5" pressure="0.74"/>
    <point x="168.74" y="33.51" pressure="0.82"/>
    <point x="167.23" y="34.87" pressure="0.9"/>
    <point x="165.97" y="36.46" pressure="0.95"/>
    <point x="165.29" y="38.37" pressure="0.99"/>
    <point x="165.17" y="40.4" pressure="1.0"/>
    <point x="165.55" y="42.39" pressure="0.99"/>
    <point x="166.36" y="44.26" pressure="0.95"/>
    <point x="167.5" y="45.93" pressure="0.9"/>
    <point x="168.88" y="47.43" pressure="0.82"/>
    <point x="170.4" y="48.77" pressure="0.74"/>
  </stroke>
  <stroke id="221" atlas="0" sx="1907" sy="424" w="8" h="5" x="0" y="235" layer="2" colour="#E1B68B" size="4.06">
    <point x="3.5" y="239.5" pressure="1.0"/>
  </stroke>
  <stroke id="222" atlas="0" sx="289" sy="350" w="12" h="40" x="87" y="38" layer="2" colour="#DBCDBE" size="4.06">
    <point x="94.5" y="73.5" pressure="0.73"/>
    <point x="94.11" y="71.51" pressure="0.78"/>
    <point x="93.77" y="69.51" pressure="0.83"/>
    <point x="93.49" y="67.5" pressure="0.88"/>
    <point x="93.22" y="65.48" pressure="0.92"/>
    <point x="92.94" y="63.47" pressure="0.96"/>
    <point x="92.59" y="61.47" pressure="0.98"/>
    <point x="92.21" y="59.48" pressure="0.99"/>
    <point x="91.87" y="57.48" pressure="1.0"/>
    <point x="91.65" y="55.46" pressure="0.99"/>
    <point x="91.66" y="53.43" pressure="0.98"/>
    <point x="91.77" y="51.4" pressure="0.96"/>
    <point x="91.89" y="49.38" pressure="0.92"/>
    <point x="92.56" y="47.46" pressure="0.88"/>
    <point x="93.43" y="45.63" pressure="0.83"/>
    <point x="93.98" y="43.67" pressure="0.78"/>
    <point x="94.69" y="41.77" pressure="0.73"/>
  </stroke>
  <stroke id="223" atlas="0" sx="1782" sy="424" w="5" h="9" x="0" y="137" layer="2" colour="#CE824D" size="4.06">
    <point x="0.5" y="141.5" pressure="1.0"/>
  </stroke>
  <stroke id="224" atlas="0" sx="463" sy="350" w="21" h="38" x="263" y="139" layer="2" colour="#A54A1F" size="4.06">
    <point x="267.5" y="143.5" pressure="0.73"/>
    <point x="267.52" y="145.53" pressure="0.78"/>
    <point x="267.86" y="147.53" pressure="0.83"/>
    <point x="268.73" y="149.37" pressure="0.88"/>
    <point x="269.85" y="151.06" pressure="0.92"/>
    <point x="271.11" y="152.65" pressure="0.96"/>
    <point x="272.4" y="154.22" pressure="0.98"/>
    <point x="273.72" y="155.76" pressure="0.99"/>
    <point x="275.0" y="157.34" pressure="1.0"/>
    <point x="275.85" y="159.18" pressure="0.99"/>
    <point x="276.96" y="160.88" pressure="0.98"/>
    <point x="277.64" y="162.79" pressure="0.96"/>
    <point x="277.85" y="164.81" pressure="0.92"/>
    <point x="278.2" y="166.81" pressure="0.88"/>
    <point x="278.49" y="168.82" pressure="0.83"/>
    <point x="279.09" y="170.76" pressure="0.78"/>
    <point x="279.66" y="172.71" pressure="0.73"/>
  </stroke>
  <stroke id="225" atlas="0" sx="1579" sy="424" w="37" h="11" x="135" y="52" layer="2" colour="#A5541F" size="4.06">
    <point x="139.5" y="58.5" pressure="0.73"/>
    <point x="141.51" y="58.19" pressure="0.79"/>
    <point x="143.52" y="57.95" pressure="0.85"/>
    <point x="145.54" y="57.71" pressure="0.9"/>
    <point x="147.55" y="57.43" pressure="0.94"/>
    <point x="149.56" y="57.19" pressure="0.97"/>
    <point x="151.59" y="57.01" pressure="0.99"/>
    <point x="153.61" y="56.87" pressure="1.0"/>
    <point x="155.64" y="56.79" pressure="0.99"/>
    <point x="157.67" y="56.78" pressure="0.97"/>
    <point x="159.7" y="56.82" pressure="0.94"/>
    <point x="161.72" y="56.96" pressure="0.9"/>
    <point x="163.74" y="57.17" pressure="0.85"/>
    <point x="165.76" y="57.37" pressure="0.79"/>
    <point x="167.77" y="57.65" pressure="0.73"/>
  </stroke>
  <stroke id="226" atlas="0" sx="415" sy="424" w="21" h="20" x="186" y="220" layer="2" colour="#120900" size="4.06">
    <point x="190.5" y="239.5" pressure="0.74"/>
    <point x="191.27" y="237.62" pressure="0.82"/>
    <point x="192.14" y="235.79" pressure="0.9"/>
    <point x="193.04" y="233.97" pressure="0.95"/>
    <point x="193.95" y="232.15" pressure="0.99"/>
    <point x="195.01" y="230.42" pressure="1.0"/>
    <point x="196.25" y="228.82" pressure="0.99"/>
    <point x="197.71" y="227.4" pressure="0.95"/>
    <point x="199.3" y="226.15" pressure="0.9"/>
    <point x="200.99" y="225.02" pressure="0.82"/>
    <point x="202.73" y="223.98" pressure="0.74"/>
  </stroke>
  <stroke id="227" atlas="0" sx="962" sy="391" w="14" h="28" x="261" y="206" layer="2" colour="#B27A4B" size="4.06">
    <point x="267.5" y="229.5" pressure="0.74"/>
    <point x="266.48" y="227.75" pressure="0.82"/>
    <point x="266.06" y="225.76" pressure="0.9"/>
    <point x="265.67" y="223.77" pressure="0.95"/>
    <point x="265.73" y="221.74" pressure="0.99"/>
    <point x="266.36" y="219.81" pressure="1.0"/>
    <point x="267.12" y="217.93" pressure="0.99"/>
    <point x="267.96" y="216.08" pressure="0.95"/>
    <point x="268.77" y="214.22" pressure="0.9"/>
    <point x="269.53" y="212.34" pressure="0.82"/>
    <point x="270.33" y="210.47" pressure="0.74"/>
  </stroke>
  <stroke id="228" atlas="0" sx="1428" sy="391" w="25" h="25" x="207" y="0" layer="2" colour="#BF622D" size="4.06">
    <point x="211.5" y="20.5" pressure="0.73"/>
    <point x="213.48" y="20.96" pressure="0.79"/>
    <point x="215.5" y="20.84" pressure="0.84"/>
    <point x="217.45" y="20.28" pressure="0.89"/>
    <point x="219.31" y="19.45" pressure="0.93"/>
    <point x="220.81" y="18.09" pressure="0.96"/>
    <point x="222.14" y="16.55" pressure="0.99"/>
    <point x="223.26" y="14.86" pressure="1.0"/>
    <point x="224.79" y="13.53" pressure="1.0"/>
    <point x="225.83" y="11.79" pressure="0.99"/>
    <point x="226.52" y="9.88" pressure="0.96"/>
    <point x="227.05" y="7.92" pressure="0.93"/>
    <point x="227.17" y="5.89" pressure="0.89"/>
    <point x="226.67" y="3.92" pressure="0.84"/>
    <point x="225.94" y="2.03" pressure="0.79"/>
    <point x="224.66" y="0.45" pressure="0.73"/>
  </stroke>
  <stroke id="229" atlas="0" sx="1886" sy="350" w="30" h="33" x="44" y="161" layer="2" colour="#791706" size="4.06">
    <point x="69.5" y="189.5" pressure="0.73"/>
    <point x="67.84" y="188.34" pressure="0.78"/>
    <point x="66.2" y="187.13" pressure="0.83"/>
    <point x="64.6" y="185.89" pressure="0.88"/>
    <point x="63.07" y="184.55" pressure="0.92"/>
    <point x="61.67" y="183.08" pressure="0.96"/>
    <point x="60.38" y="181.52" pressure="0.98"/>
    <point x="59.0" y="180.03" pressure="0.99"/>
    <point x="57.46" y="178.7" pressure="1.0"/>
    <point x="56.0" y="177.29" pressure="0.99"/>
    <point x="54.68" y="175.75" pressure="0.98"/>
    <point x="53.32" y="174.24" pressure="0.96"/>
    <point x="52.0" y="172.7" pressure="0.92"/>
    <point x="50.88" y="171.01" pressure="0.88"/>
    <point x="49.86" y="169.25" pressure="0.83"/>
    <point x="49.01" y="167.4" pressure="0.78"/>
    <point x="48.4" y="165.47" pressure="0.73"/>
  </stroke>
  <stroke id="230" atlas="0" sx="1475" sy="391" w="20" h="25" x="101" y="151" layer="2" colour="#8E240F" size="4.06">
    <point x="105.5" y="155.5" pressure="0.74"/>
    <point x="105.99" y="157.47" pressure="0.82"/>
    <point x="106.99" y="159.24" pressure="0.9"/>
    <point x="108.42" y="160.68" pressure="0.95"/>
    <point x="109.96" y="162.0" pressure="0.99"/>
    <point x="111.29" y="163.53" pressure="1.0"/>
    <point x="112.75" y="164.94" pressure="0.99"/>
    <point x="114.1" y="166.45" pressure="0.95"/>
    <point x="115.17" y="168.18" pressure="0.9"/>
    <point x="116.03" y="170.02" pressure="0.82"/>
    <point x="116.42" y="172.01" pressure="0.74"/>
  </stroke>
  <stroke id="231" atlas="0" sx="1664" sy="391" w="21" h="24" x="158" y="28" layer="2" colour="#E1BA97" size="4.06">
    <point x="162.5" y="32.5" pressure="0.74"/>
    <point x="162.73" y="34.52" pressure="0.82"/>
    <point x="163.42" y="36.43" pressure="0.9"/>
    <point x="164.41" y="38.2" pressure="0.95"/>
    <point x="165.52" y="39.9" pressure="0.99"/>
    <point x="166.79" y="41.48" pressure="1.0"/>
    <point x="168.19" y="42.95" pressure="0.99"/>
    <point x="169.74" y="44.27" pressure="0.95"/>
    <point x="171.36" y="45.48" pressure="0.9"/>
    <point x="173.04" y="46.62" pressure="0.82"/>
    <point x="174.77" y="47.69" pressure="0.74"/>
  </stroke>
  <stroke id="232" atlas="0" sx="109" sy="424" w="24" h="22" x="233" y="217" layer="2" colour="#62321B" size="4.06">
    <point x="252.5" y="221.5" pressure="0.74"/>
    <point x="250.57" y="222.12" pressure="0.82"/>
    <point x="248.72" y="222.97" pressure="0.9"/>
    <point x="246.97" y="223.99" pressure="0.95"/>
    <point x="245.52" y="225.41" pressure="0.99"/>
    <point x="244.17" y="226.93" pressure="1.0"/>
    <point x="242.9" y="228.51" pressure="0.99"/>
    <point x="241.56" y="230.03" pressure="0.95"/>
    <point x="240.17" y="231.52" pressure="0.9"/>
    <point x="238.86" y="233.07" pressure="0.82"/>
    <point x="237.61" y="234.67" pressure="0.74"/>
  </stroke>
  <stroke id="233" atlas="0" sx="1808" sy="391" w="36" h="23" x="262" y="128" layer="2" colour="#AF481D" size="4.06">
    <point x="266.5" y="146.5" pressure="0.73"/>
    <point x="268.43" y="145.88" pressure="0.78"/>
    <point x="270.46" y="145.87" pressure="0.83"/>
    <point x="272.38" y="145.21" pressure="0.88"/>
    <point x="274.4" y="144.98" pressure="0.92"/>
    <point x="276.41" y="144.66" pressure="0.96"/>
    <point x="278.4" y="144.26" pressure="0.98"/>
    <point x="280.38" y="143.81" pressure="0.99"/>
    <point x="282.17" y="142.86" pressure="1.0"/>
    <point x="283.73" y="141.55" pressure="0.99"/>
    <point x="285.12" y="140.08" pressure="0.98"/>
    <point x="286.56" y="138.65" pressure="0.96"/>
    <point x="288.14" y="137.37" pressure="0.92"/>
    <point x="289.73" y="136.11" pressure="0.88"/>
    <point x="291.33" y="134.86" pressure="0.83"/>
    <point x="292.88" y="133.55" pressure="0.78"/>
    <point x="294.16" y="131.97" pressure="0.73"/>
  </stroke>
  <stroke id="234" atlas="0" sx="1150" sy="391" w="15" h="27" x="240" y="64" layer="2" colour="#A05A2F" size="4.06">
    <point x="245.5" y="68.5" pressure="0.74"/>
    <point x="244.9" y="70.44" pressure="0.82"/>
    <point x="244.49" y="72.43" pressure="0.9"/>
    <point x="244.39" y="74.45" pressure="0.95"/>
    <point x="244.67" y="76.46" pressure="0.99"/>
    <point x="245.29" y="78.4" pressure="1.0"/>
    <point x="246.19" y="80.22" pressure="0.99"/>
    <point x="247.2" y="81.98" pressure="0.95"/>
    <point x="248.2" y="83.75" pressure="0.9"/>
    <point x="249.25" y="85.49" pressure="0.82"/>
    <point x="250.32" y="87.21" pressure="0.74"/>
  </stroke>
  <stroke id="235" atlas="0" sx="1635" sy="391" w="28" h="24" x="51" y="195" layer="2" colour="#190301" size="4.06">
    <point x="55.5" y="199.5" pressure="0.74"/>
    <point x="57.05" y="200.81" pressure="0.81"/>
    <point x="58.59" y="202.13" pressure="0.87"/>
    <point x="60.13" y="203.46" pressure="0.92"/>
    <point x="61.66" y="204.79" pressure="0.97"/>
    <point x="63.17" y="206.14" pressure="0.99"/>
    <point x="64.7" y="207.48" pressure="1.0"/>
    <point x="66.23" y="208.82" pressure="0.99"/>
    <point x="67.73" y="210.18" pressure="0.97"/>
    <point x="69.2" y="211.58" pressure="0.92"/>
    <point x="70.83" y="212.8" pressure="0.87"/>
    <point x="72.55" y="213.87" pressure="0.81"/>
    <point x="74.28" y="214.93" pressure="0.74"/>
  </stroke>
  <stroke id="236" atlas="0" sx="1204" sy="424" w="38" h="15" x="43" y="101" layer="2" colour="#9F2A0F" size="4.06">
    <point x="76.5" y="105.5" pressure="0.73"/>
    <point x="74.48" y="105.31" pressure="0.78"/>
    <point x="72.5" y="105.75" pressure="0.83"/>
    <point x="70.76" y="106.8" pressure="0.88"/>
    <point x="69.21" y="108.12" pressure="0.92"/>
    <point x="67.53" y="109.25" pressure="0.96"/>
    <point x="65.61" y="109.9" pressure="0.98"/>
    <point x="63.8" y="110.83" pressure="0.99"/>
    <point x="61.91" y="111.56" pressure="1.0"/>
    <point x="59.88" y="111.68" pressure="0.99"/>
    <point x="57.88" y="111.35" pressure="0.98"/>
    <point x="55.86" y="111.12" pressure="0.96"/>
    <point x="53.86" y="110.79" pressure="0.92"/>
    <point x="52.01" y="109.96" pressure="0.88"/>
    <point x="50.27" y="108.91" pressure="0.83"/>
    <point x="48.8" y="107.5" pressure="0.78"/>
    <point x="47.28" y="106.16" pressure="0.73"/>
  </stroke>
  <stroke id="237" atlas="0" sx="1832" sy="350" w="16" h="34" x="98" y="38" layer="2" colour="#D59057" size="4.06">
    <point x="102.5" y="67.5" pressure="0.73"/>
    <point x="103.11" y="65.56" pressure="0.8"/>
    <point x="103.88" y="63.69" pressure="0.86"/>
    <point x="104.7" y="61.83" pressure="0.91"/>
    <point x="105.52" y="59.97" pressure="0.95"/>
    <point x="106.22" y="58.07" pressure="0.98"/>
    <point x="106.89" y="56.15" pressure="1.0"/>
    <point x="107.29" y="54.16" pressure="1.0"/>
    <point x="107.77" y="52.19" pressure="0.98"/>
    <point x="108.17" y="50.2" pressure="0.95"/>
    <point x="108.36" y="48.18" pressure="0.91"/>
    <point x="108.47" y="46.15" pressure="0.86"/>
    <point x="108.92" y="44.17" pressure="0.8"/>
    <point x="109.63" y="42.27" pressure="0.73"/>
  </stroke>
  <stroke id="238" atlas="0" sx="1867" sy="424" w="9" h="5" x="131" y="235" layer="2" colour="#250703" size="4.06">
    <point x="135.5" y="239.5" pressure="1.0"/>
  </stroke>
  <stroke id="239" atlas="0" sx="890" sy="391" w="32" h="28" x="252" y="175" layer="2" colour="#93451F" size="4.06">
    <point x="279.5" y="180.5" pressure="0.73"/>
    <point x="277.5" y="180.18" pressure="0.78"/>
    <point x="275.49" y="179.89" pressure="0.83"/>
    <point x="273.46" y="179.96" pressure="0.88"/>
    <point x="271.49" y="180.48" pressure="0.92"/>
    <point x="269.63" y="181.29" pressure="0.96"/>
    <point x="268.07" y="182.58" pressure="0.98"/>
    <point x="266.53" y="183.91" pressure="0.99"/>
    <point x="264.88" y="185.08" pressure="1.0"/>
    <point x="263.32" y="186.38" pressure="0.99"/>
    <point x="261.83" y="187.76" pressure="0.98"/>
    <point x="260.47" y="189.27" pressure="0.96"/>
    <point x="259.56" y="191.09" pressure="0.92"/>
    <point x="258.99" y="193.03" pressure="0.88"/>
    <point x="258.35" y="194.96" pressure="0.83"/>
    <point x="257.59" y="196.84" pressure="0.78"/>
    <point x="256.73" y="198.68" pressure="0.73"/>
  </stroke>
  <stroke id="240" atlas="0" sx="504" sy="391" w="22" h="31" x="205" y="16" layer="2" colour="#BF602B" size="4.06">
    <point x="209.5" y="20.5" pressure="0.73"/>
    <point x="210.85" y="22.02" pressure="0.8"/>
    <point x="212.03" y="23.67" pressure="0.86"/>
    <point x="213.26" y="25.28" pressure="0.91"/>
    <point x="214.38" y="26.98" pressure="0.95"/>
    <point x="215.25" y="28.81" pressure="0.98"/>
    <point x="215.7" y="30.79" pressure="1.0"/>
    <point x="216.43" y="32.68" pressure="1.0"/>
    <point x="217.11" y="34.6" pressure="0.98"/>
    <point x="218.01" y="36.42" pressure="0.95"/>
    <point x="219.11" y="38.12" pressure="0.91"/>
    <point x="220.23" y="39.81" pressure="0.86"/>
    <point x="221.45" y="41.44" pressure="0.8"/>
    <point x="223.08" y="42.65" pressure="0.73"/>
  </stroke>
  <stroke id="241" atlas="0" sx="1517" sy="391" w="15" h="25" x="0" y="45" layer="2" colour="#C2662C" size="4.06">
    <point x="0.5" y="65.5" pressure="0.74"/>
    <point x="2.29" y="64.54" pressure="0.82"/>
    <point x="3.8" y="63.19" pressure="0.9"/>
    <point x="4.97" y="61.52" pressure="0.95"/>
    <point x="6.04" y="59.8" pressure="0.99"/>
    <point x="7.41" y="58.31" pressure="1.0"/>
    <point x="8.46" y="56.56" pressure="0.99"/>
    <point x="9.13" y="54.65" pressure="0.95"/>
    <point x="9.16" y="52.62" pressure="0.9"/>
    <point x="9.62" y="50.64" pressure="0.82"/>
    <point x="10.65" y="48.89" pressure="0.74"/>
  </stroke>
  <stroke id="242" atlas="0" sx="1719" sy="424" w="28" h="10" x="140" y="230" layer="2" colour="#110401" size="4.06">
    <point x="144.5" y="238.5" pressure="0.74"/>
    <point x="146.52" y="238.27" pressure="0.82"/>
    <point x="148.42" y="237.56" pressure="0.9"/>
    <point x="150.06" y="236.36" pressure="0.95"/>
    <point x="151.98" y="235.7" pressure="0.99"/>
    <point x="153.96" y="235.29" pressure="1.0"/>
    <point x="155.96" y="234.94" pressure="0.99"/>
    <point x="157.97" y="234.64" pressure="0.95"/>
    <point x="159.98" y="234.37" pressure="0.9"/>
    <point x="162.0" y="234.14" pressure="0.82"/>
    <point x="164.02" y="233.9" pressure="0.74"/>
  </stroke>
  <stroke id="243" atlas="0" sx="1926" sy="391" w="22" h="23" x="50" y="94" layer="2" colour="#A0290E" size="4.06">
    <point x="67.5" y="98.5" pressure="0.74"/>
    <point x="65.73" y="99.5" pressure="0.82"/>
    <point x="63.78" y="100.04" pressure="0.9"/>
    <point x="61.98" y="100.99" pressure="0.95"/>
    <point x="60.5" y="102.38" pressure="0.99"/>
    <point x="59.32" y="104.03" pressure="1.0"/>
    <point x="58.02" y="105.59" pressure="0.99"/>
    <point x="57.12" y="107.41" pressure="0.95"/>
    <point x="56.18" y="109.21" pressure="0.9"/>
    <point x="54.85" y="110.74" pressure="0.82"/>
    <point x="53.89" y="112.53" pressure="0.74"/>
  </stroke>
  <stroke id="244" atlas="0" sx="1668" sy="424" w="16" h="11" x="0" y="140" layer="2" colour="#B67546" size="4.06">
    <point x="11.5" y="145.5" pressure="0.78"/>
    <point x="9.52" y="145.04" pressure="0.91"/>
    <point x="7.49" y="145.0" pressure="0.99"/>
    <point x="5.48" y="145.24" pressure="0.99"/>
    <point x="3.61" y="146.04" pressure="0.91"/>
    <point x="1.83" y="147.02" pressure="0.78"/>
  </stroke>
  <stroke id="245" atlas="0" sx="1686" sy="391" w="13" h="24" x="250" y="216" layer="2" colour="#8A4523" size="4.06">
    <point x="254.5" y="220.5" pressure="0.74"/>
    <point x="253.99" y="222.46" pressure="0.82"/>
    <point x="254.08" y="224.49" pressure="0.9"/>
    <point x="254.74" y="226.41" pressure="0.95"/>
    <point x="255.83" y="228.12" pressure="0.99"/>
    <point x="256.39" y="230.07" pressure="1.0"/>
    <point x="256.47" y="232.1" pressure="0.99"/>
    <point x="256.61" y="234.13" pressure="0.95"/>
    <point x="256.99" y="236.12" pressure="0.9"/>
    <point x="257.86" y="237.96" pressure="0.82"/>
    <point x="259.2" y="239.49" pressure="0.74"/>
  </stroke>
  <stroke id="246" atlas="0" sx="1320" sy="424" w="26" h="14" x="138" y="226" layer="2" colour="#000000" size="4.06">
    <point x="142.5" y="238.5" pressure="0.74"/>
    <point x="143.45" y="236.7" pressure="0.82"/>
    <point x="144.8" y="235.19" pressure="0.9"/>
    <point x="146.44" y="233.99" pressure="0.95"/>
    <point x="148.25" y="233.07" pressure="0.99"/>
    <point x="150.16" y="232.38" pressure="1.0"/>
    <point x="152.12" y="231.88" pressure="0.99"/>
    <point x="154.11" y="231.49" pressure="0.95"/>
    <point x="156.12" y="231.18" pressure="0.9"/>
    <point x="158.13" y="230.92" pressure="0.82"/>
    <point x="160.15" y="230.71" pressure="0.74"/>
  </stroke>
  <stroke id="247" atlas="0" sx="1499" sy="424" w="27" h="13" x="19" y="196" layer="2" colour="#DFA879" size="4.06">
    <point x="23.5" y="202.5" pressure="0.74"/>
    <point x="25.51" y="202.8" pressure="0.82"/>
    <point x="27.51" y="202.45" pressure="0.9"/>
    <point x="29.37" y="201.65" pressure="0.95"/>
    <point x="31.25" y="200.89" pressure="0.99"/>
    <point x="33.24" y="200.44" pressure="1.0"/>
    <point x="35.27" y="200.44" pressure="0.99"/>
    <point x="37.22" y="200.99" pressure="0.95"/>
    <point x="39.01" y="201.95" pressure="0.9"/>
    <point x="40.57" y="203.24" pressure="0.82"/>
    <point x="42.03" y="204.65" pressure="0.74"/>
  </stroke>
  <stroke id="248" atlas="0" sx="206" sy="424" w="20" h="22" x="175" y="173" layer="2" colour="#9D7B5A" size="4.06">
    <point x="190.5" y="177.5" pressure="0.74"/>
    <point x="188.47" y="177.64" pressure="0.82"/>
    <point x="186.46" y="177.91" pressure="0.9"/>
    <point x="184.52" y="178.51" pressure="0.95"/>
    <point x="182.77" y="179.53" pressure="0.99"/>
    <point x="181.42" y="181.05" pressure="1.0"/>
    <point x="180.42" y="182.82" pressure="0.99"/>
    <point x="179.74" y="184.73" pressure="0.95"/>
    <point x="179.22" y="186.69" pressure="0.9"/>
    <point x="178.98" y="188.71" pressure="0.82"/>
    <point x="179.11" y="190.73" pressure="0.74"/>
  </stroke>
  <stroke id="249" atlas="0" sx="918" sy="424" w="26" h="17" x="211" y="33" layer="2" colour="#E6783C" size="4.06">
    <point x="232.5" y="37.5" pressure="0.74"/>
    <point x="231.52" y="39.28" pressure="0.82"/>
    <point x="230.08" y="40.71" pressure="0.9"/>
    <point x="228.34" y="41.75" pressure="0.95"/>
    <point x="226.46" y="42.52" pressure="0.99"/>
    <point x="224.56" y="43.23" pressure="1.0"/>
    <point x="222.76" y="44.18" pressure="0.99"/>
    <point x="220.95" y="45.1" pressure="0.95"/>
    <point x="219.04" y="45.78" pressure="0.9"/>
    <point x="217.03" y="46.06" pressure="0.82"/>
    <point x="215.01" y="45.83" pressure="0.74"/>
  </stroke>
  <stroke id="250" atlas="0" sx="1762" sy="350" w="13" h="35" x="27" y="132" layer="2" colour="#AF4330" size="4.06">
    <point x="31.5" y="136.5" pressure="0.73"/>
    <point x="31.75" y="138.51" pressure="0.8"/>
    <point x="31.98" y="140.53" pressure="0.86"/>
    <point x="32.18" y="142.55" pressure="0.91"/>
    <point x="32.44" y="144.57" pressure="0.95"/>
    <point x="32.79" y="146.56" pressure="0.98"/>
    <point x="33.2" y="148.55" pressure="1.0"/>
    <point x="33.64" y="150.53" pressure="1.0"/>
    <point x="34.09" y="152.51" pressure="0.98"/>
    <point x="34.56" y="154.49" pressure="0.95"/>
    <point x="34.99" y="156.47" pressure="0.91"/>
    <point x="35.31" y="158.48" pressure="0.86"/>
    <point x="35.69" y="160.47" pressure="0.8"/>
    <point x="36.12" y="162.45" pressure="0.73"/>
  </stroke>
  <stroke id="251" atlas="0" sx="1397" sy="424" w="41" h="13" x="133" y="94" layer="2" colour="#FBA13D" size="4.06">
    <point x="169.5" y="98.5" pressure="0.73"/>
    <point x="167.52" y="98.93" pressure="0.78"/>
    <point x="165.49" y="99.11" pressure="0.83"/>
    <point x="163.48" y="98.83" pressure="0.88"/>
    <point x="161.46" y="98.71" pressure="0.92"/>
    <point x="159.45" y="99.01" pressure="0.96"/>
    <point x="157.44" y="99.3" pressure="0.98"/>
    <point x="155.41" y="99.23" pressure="0.99"/>
    <point x="153.4" y="99.49" pressure="1.0"/>
    <point x="151.44" y="100.03" pressure="0.99"/>
    <point x="149.5" y="100.62" pressure="0.98"/>
    <point x="147.47" y="100.67" pressure="0.96"/>
    <point x="145.55" y="101.33" pressure="0.92"/>
    <point x="143.66" y="102.06" pressure="0.88"/>
    <point x="141.64" y="102.31" pressure="0.83"/>
    <point x="139.65" y="101.94" pressure="0.78"/>
    <point x="137.64" y="102.19" pressure="0.73"/>
  </stroke>
  <stroke id="252" atlas="0" sx="811" sy="424" w="26" h="18" x="194" y="170" layer="2" colour="#2B100A" size="4.06">
    <point x="215.5" y="174.5" pressure="0.74"/>
    <point x="213.47" y="174.44" pressure="0.82"/>
    <point x="211.51" y="174.98" pressure="0.9"/>
    <point x="209.67" y="175.82" pressure="0.95"/>
    <point x="207.91" y="176.84" pressure="0.99"/>
    <point x="206.2" y="177.93" pressure="1.0"/>
    <point x="204.51" y="179.06" pressure="0.99"/>
    <point x="202.86" y="180.24" pressure="0.95"/>
    <point x="201.19" y="181.39" pressure="0.9"/>
    <point x="199.51" y="182.53" pressure="0.82"/>
    <point x="197.84" y="183.69" pressure="0.74"/>
  </stroke>
  <stroke id="253" atlas="0" sx="1538" sy="424" w="40" h="12" x="164" y="194" layer="2" colour="#060100" size="4.06">
    <point x="168.5" y="201.5" pressure="0.73"/>
    <point x="170.01" y="200.14" pressure="0.78"/>
    <point x="171.87" y="199.33" pressure="0.83"/>
    <point x="173.87" y="198.97" pressure="0.88"/>
    <point x="175.9" y="198.89" pressure="0.92"/>
    <point x="177.92" y="199.07" pressure="0.96"/>
    <point x="179.94" y="199.3" pressure="0.98"/>
    <point x="181.95" y="199.51" pressure="0.99"/>
    <point x="183.98" y="199.67" pressure="1.0"/>
    <point x="186.0" y="199.79" pressure="0.99"/>
    <point x="188.03" y="199.86" pressure="0.98"/>
    <point x="190.06" y="199.76" pressure="0.96"/>
    <point x="192.07" y="199.45" pressure="0.92"/>
    <point x="193.98" y="198.77" pressure="0.88"/>
    <point x="195.97" y="198.38" pressure="0.83"/>
    <point x="197.98" y="198.09" pressure="0.78"/>
    <point x="200.0" y="197.88" pressure="0.73"/>
  </stroke>
  <stroke id="254" atlas="0" sx="1748" sy="424" w="27" h="10" x="97" y="230" layer="2" colour="#030100" size="4.06">
    <point x="119.5" y="239.5" pressure="0.74"/>
    <point x="118.42" y="237.78" pressure="0.82"/>
    <point x="116.96" y="236.38" pressure="0.9"/>
    <point x="115.18" y="235.38" pressure="0.95"/>
    <point x="113.26" y="234.75" pressure="0.99"/>
    <point x="111.27" y="234.35" pressure="1.0"/>
    <point x="109.25" y="234.13" pressure="0.99"/>
    <point x="107.23" y="234.34" pressure="0.95"/>
    <point x="105.31" y="235.01" pressure="0.9"/>
    <point x="103.35" y="235.53" pressure="0.82"/>
    <point x="101.35" y="235.88" pressure="0.74"/>
  </stroke>
  <stroke id="255" atlas="0" sx="256" sy="350" w="17" h="40" x="83" y="60" layer="2" colour="#E5D7CC" size="4.06">
    <point x="87.5" y="64.5" pressure="0.73"/>
    <point x="87.63" y="66.53" pressure="0.78"/>
    <point x="87.77" y="68.55" pressure="0.83"/>
    <point x="87.91" y="70.58" pressure="0.88"/>
    <point x="88.11" y="72.6" pressure="0.92"/>
    <point x="88.41" y="74.6" pressure="0.96"/>
    <point x="88.78" y="76.6" pressure="0.98"/>
    <point x="89.18" y="78.59" pressure="0.99"/>
    <point x="89.67" y="80.56" pressure="1.0"/>
    <point x="90.22" y="82.51" pressure="0.99"/>
    <point x="90.86" y="84.44" pressure="0.98"/>
    <point x="91.55" y="86.35" pressure="0.96"/>
    <point x="92.31" y="88.23" pressure="0.92"/>
    <point x="93.14" y="90.09" pressure="0.88"/>
    <point x="94.02" y="91.91" pressure="0.83"/>
    <point x="94.97" y="93.71" pressure="0.78"/>
    <point x="95.98" y="95.47" pressure="0.73"/>
  </stroke>
  <stroke id="256" atlas="0" sx="1496" sy="391" w="20" h="25" x="262" y="211" layer="2" colour="#DB9A63" size="4.06">
    <point x="266.5" y="231.5" pressure="0.74"/>
    <point x="268.35" y="230.66" pressure="0.82"/>
    <point x="269.96" y="229.42" pressure="0.9"/>
    <point x="271.3" y="227.91" pressure="0.95"/>
    <point x="272.53" y="226.29" pressure="0.99"/>
    <point x="273.82" y="224.72" pressure="1.0"/>
    <point x="274.76" y="222.92" pressure="0.99"/>
    <point x="275.41" y="221.0" pressure="0.95"/>
    <point x="276.07" y="219.08" pressure="0.9"/>
    <point x="276.73" y="217.16" pressure="0.82"/>
    <point x="277.36" y="215.23" pressure="0.74"/>
  </stroke>
  <stroke id="257" atlas="0" sx="134" sy="424" w="23" h="22" x="197" y="172" layer="2" colour="#35110A" size="4.06">
    <point x="215.5" y="176.5" pressure="0.74"/>
    <point x="213.72" y="177.47" pressure="0.82"/>
    <point x="212.32" y="178.94" pressure="0.9"/>
    <point x="211.24" y="180.66" pressure="0.95"/>
    <point x="210.08" y="182.33" pressure="0.99"/>
    <point x="208.61" y="183.73" pressure="1.0"/>
    <point x="207.16" y="185.15" pressure="0.99"/>
    <point x="205.67" y="186.53" pressure="0.95"/>
    <point x="204.13" y="187.85" pressure="0.9"/>
    <point x="202.59" y="189.17" pressure="0.82"/>
    <point x="200.8" y="190.13" pressure="0.74"/>
  </stroke>
  <stroke id="258" atlas="0" sx="1032" sy="424" w="36" h="16" x="122" y="136" layer="2" colour="#390905" size="4.06">
    <point x="126.5" y="140.5" pressure="0.73"/>
    <point x="128.44" y="141.11" pressure="0.79"/>
    <point x="130.46" y="141.32" pressure="0.85"/>
    <point x="132.47" y="141.57" pressure="0.9"/>
    <point x="134.48" y="141.87" pressure="0.94"/>
    <point x="136.49" y="142.13" pressure="0.97"/>
    <point x="138.46" y="142.61" pressure="0.99"/>
    <point x="140.42" y="143.15" pressure="1.0"/>
    <point x="142.38" y="143.67" pressure="0.99"/>
    <point x="144.34" y="144.21" pressure="0.97"/>
    <point x="146.27" y="144.83" pressure="0.94"/>
    <point x="148.21" y="145.45" pressure="0.9"/>
    <point x="150.14" y="146.08" pressure="0.85"/>
    <point x="152.06" y="146.72" pressure="0.79"/>
    <point x="154.01" y="147.28" pressure="0.73"/>
  </stroke>
  <stroke id="259" atlas="0" sx="945" sy="424" w="23" h="17" x="0" y="206" layer="2" colour="#F5B683" size="4.06">
    <point x="0.5" y="218.5" pressure="0.74"/>
    <point x="2.4" y="217.78" pressure="0.82"/>
    <point x="4.03" y="216.58" pressure="0.9"/>
    <point x="5.61" y="215.3" pressure="0.95"/>
    <point x="7.34" y="214.24" pressure="0.99"/>
    <point x="9.31" y="213.75" pressure="1.0"/>
    <point x="11.28" y="213.24" pressure="0.99"/>
    <point x="13.19" y="212.56" pressure="0.95"/>
    <point x="15.08" y="211.82" pressure="0.9"/>
    <point x="16.96" y="211.04" pressure="0.82"/>
    <point x="18.78" y="210.15" pressure="0.74"/>
  </stroke>
  <stroke id="260" atlas="0" sx="1788" sy="424" w="5" h="9" x="315" y="100" layer="2" colour="#B47D51" size="4.06">
    <point x="319.5" y="104.5" pressure="1.0"/>
  </stroke>
  <stroke id="261" atlas="0" sx="838" sy="424" w="26" h="18" x="135" y="144" layer="2" colour="#410600" size="4.06">
    <point x="139.5" y="157.5" pressure="0.74"/>
    <point x="140.63" y="155.82" pressure="0.82"/>
    <point x="142.23" y="154.57" pressure="0.9"/>
    <point x="144.14" y="153.86" pressure="0.95"/>
    <point x="145.75" y="152.63" pressure="0.99"/>
    <point x="146.97" y="151.0" pressure="1.0"/>
    <point x="148.58" y="149.78" pressure="0.99"/>
    <point x="150.49" y="149.08" pressure="0.95"/>
    <point x="152.5" y="148.78" pressure="0.9"/>
    <point x="154.52" y="148.63" pressure="0.82"/>
    <point x="156.55" y="148.53" pressure="0.74"/>
  </stroke>
  <stroke id="262" atlas="0" sx="1439" sy="424" w="30" h="13" x="9" y="183" layer="2" colour="#BD885E" size="4.06">
    <point x="13.5" y="189.5" pressure="0.74"/>
    <point x="15.52" y="189.7" pressure="0.81"/>
    <point x="17.52" y="189.37" pressure="0.88"/>
    <point x="19.54" y="189.15" pressure="0.94"/>
    <point x="21.54" y="188.79" pressure="0.98"/>
    <point x="23.51" y="188.31" pressure="1.0"/>
    <point x="25.48" y="187.8" pressure="1.0"/>
    <point x="27.5" y="187.65" pressure="0.98"/>
    <point x="29.47" y="188.14" pressure="0.94"/>
    <point x="31.3" y="189.02" pressure="0.88"/>
    <point x="32.96" y="190.18" pressure="0.81"/>
    <point x="34.48" y="191.53" pressure="0.74"/>
  </stroke>
  <stroke id="263" atlas="0" sx="977" sy="391" w="14" h="28" x="12" y="185" layer="2" colour="#DA9E6E" size="4.06">
    <point x="21.5" y="208.5" pressure="0.74"/>
    <point x="20.52" y="206.72" pressure="0.82"/>
    <point x="20.06" y="204.74" pressure="0.9"/>
    <point x="19.03" y="202.99" pressure="0.95"/>
    <point x="17.81" y="201.37" pressure="0.99"/>
    <point x="16.99" y="199.51" pressure="1.0"/>
    <point x="16.5" y="197.54" pressure="0.99"/>
    <point x="16.56" y="195.51" pressure="0.95"/>
    <point x="16.7" y="193.49" pressure="0.9"/>
    <point x="16.68" y="191.46" pressure="0.82"/>
    <point x="16.72" y="189.43" pressure="0.74"/>
  </stroke>
  <stroke id="264" atlas="0" sx="274" sy="350" w="14" h="40" x="221" y="90" layer="2" colour="#A52E11" size="4.06">
    <point x="230.5" y="94.5" pressure="0.73"/>
    <point x="229.43" y="96.23" pressure="0.78"/>
    <point x="228.72" y="98.13" pressure="0.83"/>
    <point x="228.23" y="100.1" pressure="0.88"/>
    <point x="228.28" y="102.13" pressure="0.92"/>
    <point x="227.71" y="104.07" pressure="0.96"/>
    <point x="227.68" y="106.1" pressure="0.98"/>
    <point x="228.02" y="108.1" pressure="0.99"/>
    <point x="227.83" y="110.13" pressure="1.0"/>
    <point x="227.93" y="112.15" pressure="0.99"/>
    <point x="227.89" y="114.18" pressure="0.98"/>
    <point x="227.39" y="116.15" pressure="0.96"/>
    <point x="226.51" y="117.98" pressure="0.92"/>
    <point x="225.74" y="119.86" pressure="0.88"/>
    <point x="225.19" y="121.81" pressure="0.83"/>
    <point x="225.25" y="123.84" pressure="0.78"/>
    <point x="224.96" y="125.85" pressure="0.73"/>
  </stroke>
  <stroke id="265" atlas="0" sx="1470" sy="424" w="28" h="13" x="122" y="134" layer="2" colour="#4D1510" size="4.06">
    <point x="126.5" y="138.5" pressure="0.74"/>
    <point x="128.48" y="138.94" pressure="0.82"/>
    <point x="130.51" y="139.04" pressure="0.9"/>
    <point x="132.54" y="139.04" pressure="0.95"/>
    <point x="134.57" y="139.01" pressure="0.99"/>
    <point x="136.59" y="138.81" pressure="1.0"/>
    <point x="138.6" y="139.11" pressure="0.99"/>
    <point x="140.47" y="139.9" pressure="0.95"/>
    <point x="142.15" y="141.04" pressure="0.9"/>
    <point x="143.93" y="142.01" pressure="0.82"/>
    <point x="145.77" y="142.86" pressure="0.74"/>
  </stroke>
  <stroke id="266" atlas="0" sx="801" sy="391" w="21" h="29" x="84" y="182" layer="2" colour="#741204" size="4.06">
    <point x="100.5" y="206.5" pressure="0.74"/>
    <point x="100.22" y="204.49" pressure="0.81"/>
    <point x="99.73" y="202.52" pressure="0.87"/>
    <point x="99.0" y="200.62" pressure="0.92"/>
    <point x="98.06" y="198.83" pressure="0.97"/>
    <point x="96.97" y="197.11" pressure="0.99"/>
    <point x="95.75" y="195.49" pressure="1.0"/>
    <point x="94.46" y="193.92" pressure="0.99"/>
    <point x="93.14" y="192.38" pressure="0.97"/>
    <point x="91.82" y="190.84" pressure="0.92"/>
    <point x="90.5" y="189.29" pressure="0.87"/>
    <point x="89.19" y="187.75" pressure="0.81"/>
    <point x="87.93" y="186.16" pressure="0.74"/>
  </stroke>
  <stroke id="267" atlas="0" sx="1445" sy="350" w="14" h="36" x="37" y="85" layer="2" colour="#B02A0F" size="4.06">
    <point x="43.5" y="116.5" pressure="0.73"/>
    <point x="42.56" y="114.7" pressure="0.79"/>
    <point x="41.93" y="112.77" pressure="0.85"/>
    <point x="41.6" y="110.77" pressure="0.9"/>
    <point x="41.37" y="108.75" pressure="0.94"/>
    <point x="41.39" y="106.72" pressure="0.97"/>
    <point x="41.4" y="104.69" pressure="0.99"/>
    <point x="41.42" y="102.66" pressure="1.0"/>
    <point x="41.64" y="100.64" pressure="0.99"/>
    <point x="42.07" y="98.66" pressure="0.97"/>
    <point x="42.68" y="96.72" pressure="0.94"/>
    <point x="43.43" y="94.84" pressure="0.9"/>
    <point x="44.2" y="92.96" pressure="0.85"/>
    <point x="45.5" y="91.4" pressure="0.79"/>
    <point x="46.3" y="89.53" pressure="0.73"/>
  </stroke>
  <stroke id="268" atlas="0" sx="992" sy="391" w="13" h="28" x="32" y="78" layer="2" colour="#B23014" size="4.06">
    <point x="36.5" y="101.5" pressure="0.74"/>
    <point x="37.18" y="99.59" pressure="0.82"/>
    <point x="37.94" y="97.71" pressure="0.9"/>
    <point x="38.72" y="95.83" pressure="0.95"/>
    <point x="39.35" y="93.9" pressure="0.99"/>
    <point x="39.92" y="91.95" pressure="1.0"/>
    <point x="39.93" y="89.92" pressure="0.99"/>
    <point x="40.09" y="87.9" pressure="0.95"/>
    <point x="40.58" y="85.93" pressure="0.9"/>
    <point x="40.59" y="83.9" pressure="0.82"/>
    <point x="41.21" y="81.97" pressure="0.74"/>
  </stroke>
  <stroke id="269" atlas="0" sx="1919" sy="297" w="10" h="41" x="24" y="102" layer="2" colour="#A52B0E" size="4.06">
    <point x="28.5" y="138.5" pressure="0.73"/>
    <point x="28.5" y="136.47" pressure="0.78"/>
    <point x="28.55" y="134.44" pressure="0.83"/>
    <point x="28.62" y="132.41" pressure="0.88"/>
    <point x="28.64" y="130.38" pressure="0.92"/>
    <point x="28.55" y="128.35" pressure="0.96"/>
    <point x="28.38" y="126.33" pressure="0.98"/>
    <point x="28.45" y="124.3" pressure="0.99"/>
    <point x="28.73" y="122.29" pressure="1.0"/>
    <point x="28.79" y="120.26" pressure="0.99"/>
    <point x="28.82" y="118.23" pressure="0.98"/>
    <point x="28.95" y="116.21" pressure="0.96"/>
    <point x="29.13" y="114.19" pressure="0.92"/>
    <point x="28.95" y="112.16" pressure="0.88"/>
    <point x="28.88" y="110.13" pressure="0.83"/>
    <point x="29.03" y="108.11" pressure="0.78"/>
    <point x="29.38" y="106.11" pressure="0.73"/>
  </stroke>
  <stroke id="270" atlas="0" sx="1062" sy="391" w="24" h="27" x="6" y="143" layer="2" colour="#B57549" size="4.06">
    <point x="10.5" y="147.5" pressure="0.73"/>
    <point x="10.28" y="149.52" pressure="0.8"/>
    <point x="10.68" y="151.51" pressure="0.86"/>
    <point x="11.59" y="153.32" pressure="0.91"/>
    <point x="12.3" y="155.22" pressure="0.95"/>
    <point x="12.77" y="157.2" pressure="0.98"/>
    <point x="13.83" y="158.93" pressure="1.0"/>
    <point x="15.33" y="160.3" pressure="1.0"/>
    <point x="17.19" y="161.11" pressure="0.98"/>
    <point x="18.96" y="162.11" pressure="0.95"/>
    <point x="20.94" y="162.53" pressure="0.91"/>
    <point x="22.85" y="163.22" pressure="0.86"/>
    <point x="24.61" y="164.23" pressure="0.8"/>
    <point x="26.12" y="165.6" pressure="0.73"/>
  </stroke>
  <stroke id="271" atlas="0" sx="1743" sy="350" w="18" h="35" x="216" y="88" layer="2" colour="#B02F0F" size="4.06">
    <point x="229.5" y="92.5" pressure="0.73"/>
    <point x="228.42" y="94.22" pressure="0.79"/>
    <point x="227.4" y="95.97" pressure="0.85"/>
    <point x="226.45" y="97.77" pressure="0.9"/>
    <point x="225.61" y="99.62" pressure="0.94"/>
    <point x="224.89" y="101.52" pressure="0.97"/>
    <point x="224.22" y="103.43" pressure="0.99"/>
    <point x="223.68" y="105.39" pressure="1.0"/>
    <point x="223.21" y="107.36" pressure="0.99"/>
    <point x="222.77" y="109.34" pressure="0.97"/>
    <point x="222.31" y="111.32" pressure="0.94"/>
    <point x="221.84" y="113.3" pressure="0.9"/>
    <point x="221.35" y="115.27" pressure="0.85"/>
    <point x="220.82" y="117.22" pressure="0.79"/>
    <point x="220.26" y="119.18" pressure="0.73"/>
  </stroke>
  <stroke id="272" atlas="0" sx="1804" sy="424" w="19" h="6" x="117" y="234" layer="2" colour="#290A02" size="4.06">
    <point x="131.5" y="239.5" pressure="0.78"/>
    <point x="129.53" y="239.0" pressure="0.91"/>
    <point x="127.51" y="239.09" pressure="0.99"/>
    <point x="125.53" y="238.64" pressure="0.99"/>
    <point x="123.51" y="238.84" pressure="0.91"/>
    <point x="121.64" y="239.65" pressure="0.78"/>
  </stroke>
  <stroke id="273" atlas="0" sx="1717" sy="350" w="25" h="35" x="258" y="152" layer="2" colour="#9C4A21" size="4.06">
    <point x="278.5" y="182.5" pressure="0.73"/>
    <point x="277.52" y="180.72" pressure="0.78"/>
    <point x="276.17" y="179.21" pressure="0.83"/>
    <point x="274.47" y="178.09" pressure="0.88"/>
    <point x="272.52" y="177.53" pressure="0.92"/>
    <point x="270.84" y="176.39" pressure="0.96"/>
    <point x="269.55" y="174.82" pressure="0.98"/>
    <point x="268.39" y="173.16" pressure="0.99"/>
    <point x="266.82" y="171.87" pressure="1.0"/>
    <point x="265.71" y="170.17" pressure="0.99"/>
    <point x="265.04" y="168.25" pressure="0.98"/>
    <point x="264.39" y="166.33" pressure="0.96"/>
    <point x="263.41" y="164.55" pressure="0.92"/>
    <point x="262.91" y="162.59" pressure="0.88"/>
    <point x="262.77" y="160.56" pressure="0.83"/>
    <point x="262.97" y="158.54" pressure="0.78"/>
    <point x="263.18" y="156.52" pressure="0.73"/>
  </stroke>
  <stroke id="274" atlas="0" sx="879" sy="391" w="10" h="29" x="82" y="56" layer="2" colour="#FFF1E5" size="4.06">
    <point x="87.5" y="60.5" pressure="0.74"/>
    <point x="87.02" y="62.47" pressure="0.82"/>
    <point x="86.72" y="64.48" pressure="0.9"/>
    <point x="86.5" y="66.5" pressure="0.95"/>
    <point x="86.36" y="68.52" pressure="0.99"/>
    <point x="86.3" y="70.55" pressure="1.0"/>
    <point x="86.32" y="72.58" pressure="0.99"/>
    <point x="86.45" y="74.61" pressure="0.95"/>
    <point x="86.66" y="76.63" pressure="0.9"/>
    <point x="86.95" y="78.64" pressure="0.82"/>
    <point x="87.31" y="80.63" pressure="0.74"/>
  </stroke>
  <stroke id="275" atlas="0" sx="1877" sy="424" w="9" h="5" x="183" y="235" layer="2" colour="#000000" size="4.06">
    <point x="187.5" y="239.5" pressure="1.0"/>
  </stroke>
  <stroke id="276" atlas="0" sx="946" sy="391" w="15" h="28" x="8" y="203" layer="2" colour="#E1A574" size="4.06">
    <point x="18.5" y="207.5" pressure="0.74"/>
    <point x="18.25" y="209.51" pressure="0.82"/>
    <point x="17.51" y="211.41" pressure="0.9"/>
    <point x="16.52" y="213.18" pressure="0.95"/>
    <point x="15.7" y="215.04" pressure="0.99"/>
    <point x="14.89" y="216.9" pressure="1.0"/>
    <point x="14.54" y="218.9" pressure="0.99"/>
    <point x="14.06" y="220.87" pressure="0.95"/>
    <point x="13.36" y="222.78" pressure="0.9"/>
    <point x="12.65" y="224.68" pressure="0.82"/>
    <point x="11.79" y="226.51" pressure="0.74"/>
  </stroke>
  <stroke id="277" atlas="0" sx="1617" sy="424" w="33" h="11" x="139" y="93" layer="2" colour="#D58935" size="4.06">
    <point x="167.5" y="99.5" pressure="0.74"/>
    <point x="165.52" y="99.07" pressure="0.81"/>
    <point x="163.62" y="98.34" pressure="0.87"/>
    <point x="161.65" y="97.86" pressure="0.92"/>
    <point x="159.62" y="97.8" pressure="0.97"/>
    <point x="157.64" y="97.34" pressure="0.99"/>
    <point x="155.62" y="97.45" pressure="1.0"/>
    <point x="153.61" y="97.17" pressure="0.99"/>
    <point x="151.58" y="97.24" pressure="0.97"/>
    <point x="149.62" y="97.77" pressure="0.92"/>
    <point x="147.62" y="98.12" pressure="0.87"/>
    <point x="145.59" y="98.23" pressure="0.81"/>
    <point x="143.59" y="97.88" pressure="0.74"/>
  </stroke>
  <stroke id="278" atlas="0" sx="861" sy="391" w="17" h="29" x="33" y="112" layer="2" colour="#B62B0F" size="4.06">
    <point x="45.5" y="116.5" pressure="0.74"/>
    <point x="45.09" y="118.49" pressure="0.81"/>
    <point x="45.08" y="120.52" pressure="0.88"/>
    <point x="44.8" y="122.53" pressure="0.94"/>
    <point x="43.94" y="124.37" pressure="0.98"/>
    <point x="42.54" y="125.84" pressure="1.0"/>
    <point x="41.5" y="127.58" pressure="1.0"/>
    <point x="40.83" y="129.5" pressure="0.98"/>
    <point x="40.19" y="131.43" pressure="0.94"/>
    <point x="39.08" y="133.12" pressure="0.88"/>
    <point x="38.22" y="134.96" pressure="0.81"/>
    <point x="37.63" y="136.9" pressure="0.74"/>
  </stroke>
  <stroke id="279" atlas="0" sx="1707" sy="424" w="5" h="11" x="0" y="102" layer="2" colour="#CB7F4D" size="4.06">
    <point x="0.5" y="108.5" pressure="0.91"/>
    <point x="0.4" y="106.47" pressure="0.91"/>
  </stroke>
  <stroke id="280" atlas="0" sx="1020" sy="391" w="12" h="28" x="194" y="83" layer="2" colour="#E47A2D" size="4.06">
    <point x="198.5" y="87.5" pressure="0.74"/>
    <point x="198.77" y="89.51" pressure="0.82"/>
    <point x="198.8" y="91.54" pressure="0.9"/>
    <point x="199.28" y="93.51" pressure="0.95"/>
    <point x="200.3" y="95.27" pressure="0.99"/>
    <point x="200.92" y="97.2" pressure="1.0"/>
    <point x="201.01" y="99.23" pressure="0.99"/>
    <point x="200.7" y="101.23" pressure="0.95"/>
    <point x="200.03" y="103.15" pressure="0.9"/>
    <point x="199.13" y="104.97" pressure="0.82"/>
    <point x="198.05" y="106.69" pressure="0.74"/>
  </stroke>
  <stroke id="281" atlas="0" sx="651" sy="424" w="26" h="19" x="7" y="122" layer="2" colour="#AE734A" size="4.06">
    <point x="11.5" y="136.5" pressure="0.74"/>
    <point x="13.41" y="135.8" pressure="0.82"/>
    <point x="15.25" y="134.94" pressure="0.9"/>
    <point x="17.13" y="134.19" pressure="0.95"/>
    <point x="18.99" y="133.38" pressure="0.99"/>
    <point x="20.8" y="132.45" pressure="1.0"/>
    <point x="22.59" y="131.51" pressure="0.99"/>
    <point x="24.31" y="130.42" pressure="0.95"/>
    <point x="25.85" y="129.1" pressure="0.9"/>
    <point x="27.19" y="127.58" pressure="0.82"/>
    <point x="28.27" y="125.86" pressure="0.74"/>
  </stroke>
  <stroke id="282" atlas="0" sx="1122" sy="424" w="24" h="16" x="164" y="0" layer="2" colour="#E56D2B" size="4.06">
    <point x="183.5" y="0.5" pressure="0.74"/>
    <point x="182.82" y="2.41" pressure="0.82"/>
    <point x="181.86" y="4.2" pressure="0.9"/>
    <point x="180.42" y="5.63" pressure="0.95"/>
    <point x="178.64" y="6.61" pressure="0.99"/>
    <point x="176.8" y="7.47" pressure="1.0"/>
    <point x="174.96" y="8.32" pressure="0.99"/>
    <point x="173.19" y="9.31" pressure="0.95"/>
    <point x="171.56" y="10.52" pressure="0.9"/>
    <point x="169.79" y="11.52" pressure="0.82"/>
    <point x="167.88" y="12.21" pressure="0.74"/>
  </stroke>
  <stroke id="283" atlas="0" sx="1916" sy="424" w="5" h="5" x="0" y="235" layer="2" colour="#E9B987" size="4.06">
    <point x="0.5" y="239.5" pressure="1.0"/>
  </stroke>
  <stroke id="284" atlas="0" sx="1006" sy="391" w="13" h="28" x="193" y="84" layer="2" colour="#DC853D" size="4.06">
    <point x="200.5" y="88.5" pressure="0.74"/>
    <point x="200.91" y="90.49" pressure="0.82"/>
    <point x="201.3" y="92.48" pressure="0.9"/>
    <point x="201.64" y="94.48" pressure="0.95"/>
    <point x="201.88" y="96.5" pressure="0.99"/>
    <point x="201.83" y="98.53" pressure="1.0"/>
    <point x="201.44" y="100.52" pressure="0.99"/>
    <point x="200.75" y="102.43" pressure="0.95"/>
    <point x="199.82" y="104.23" pressure="0.9"/>
    <point x="198.72" y="105.94" pressure="0.82"/>
    <point x="197.52" y="107.57" pressure="0.74"/>
  </stroke>
  <stroke id="285" atlas="0" sx="1887" sy="424" w="9" h="5" x="136" y="235" layer="2" colour="#000000" size="4.06">
    <point x="140.5" y="239.5" pressure="1.0"/>
  </stroke>
  <stroke id="286" atlas="0" sx="1794" sy="424" w="9" h="8" x="257" y="232" layer="2" colour="#9C562E" size="4.06">
    <point x="261.5" y="236.5" pressure="0.91"/>
    <point x="261.04" y="238.48" pressure="0.91"/>
  </stroke>
  <stroke id="287" atlas="0" sx="1243" sy="424" w="27" h="15" x="103" y="151" layer="2" colour="#83210E" size="4.06">
    <point x="107.5" y="155.5" pressure="0.74"/>
    <point x="109.31" y="156.42" pressure="0.82"/>
    <point x="111.04" y="157.49" pressure="0.9"/>
    <point x="112.77" y="158.55" pressure="0.95"/>
    <point x="114.48" y="159.64" pressure="0.99"/>
    <point x="116.25" y="160.63" pressure="1.0"/>
    <point x="118.17" y="161.3" pressure="0.99"/>
    <point x="120.2" y="161.34" pressure="0.95"/>
    <point x="122.12" y="162.0" pressure="0.9"/>
    <point x="124.15" y="162.03" pressure="0.82"/>
    <point x="126.12" y="161.55" pressure="0.74"/>
  </stroke>
  <stroke id="288" atlas="0" sx="1897" sy="424" w="9" h="5" x="277" y="0" layer="2" colour="#C77B4F" size="4.06">
    <point x="281.5" y="0.5" pressure="1.0"/>
  </stroke>
  <stroke id="289" atlas="0" sx="1347" sy="424" w="25" h="14" x="295" y="98" layer="2" colour="#C28557" size="4.06">
    <point x="318.5" y="102.5" pressure="0.74"/>
    <point x="316.78" y="103.58" pressure="0.82"/>
    <point x="314.84" y="104.17" pressure="0.9"/>
    <point x="312.83" y="104.44" pressure="0.95"/>
    <point x="310.8" y="104.62" pressure="0.99"/>
    <point x="308.78" y="104.82" pressure="1.0"/>
    <point x="306.85" y="105.43" pressure="0.99"/>
    <point x="304.82" y="105.47" pressure="0.95"/>
    <point x="302.86" y="106.02" pressure="0.9"/>
    <point x="301.08" y="106.99" pressure="0.82"/>
    <point x="299.34" y="108.03" pressure="0.74"/>
  </stroke>
  <stroke id="290" atlas="0" sx="678" sy="424" w="26" h="19" x="183" y="154" layer="2" colour="#B09E88" size="4.06">
    <point x="187.5" y="168.5" pressure="0.74"/>
    <point x="188.99" y="167.12" pressure="0.82"/>
    <point x="190.82" y="166.24" pressure="0.9"/>
    <point x="192.79" y="165.76" pressure="0.95"/>
    <point x="194.61" y="164.87" pressure="0.99"/>
    <point x="196.13" y="163.52" pressure="1.0"/>
    <point x="197.31" y="161.87" pressure="0.99"/>
    <point x="198.89" y="160.59" pressure="0.95"/>
    <point x="200.67" y="159.61" pressure="0.9"/>
    <point x="202.57" y="158.89" pressure="0.82"/>
    <point x="204.58" y="158.68" pressure="0.74"/>
  </stroke>
  <stroke id="291" atlas="0" sx="1685" sy="424" w="11" h="11" x="309" y="99" layer="2" colour="#D78857" size="4.06">
    <point x="313.5" y="103.5" pressure="0.81"/>
    <point x="315.45" y="104.08" pressure="0.98"/>
    <point x="317.35" y="104.79" pressure="0.98"/>
    <point x="319.11" y="105.8" pressure="0.81"/>
  </stroke>
  <stroke id="292" atlas="0" sx="1697" sy="424" w="9" h="11" x="311" y="100" layer="2" colour="#C47C4E" size="4.06">
    <point x="315.5" y="104.5" pressure="0.85"/>
    <point x="317.22" y="105.57" pressure="1.0"/>
    <point x="318.78" y="106.88" pressure="0.85"/>
  </stroke>
  <stroke id="293" atlas="0" sx="390" sy="424" w="24" h="20" x="171" y="160" layer="2" colour="#9F7A59" size="4.06">
    <point x="190.5" y="175.5" pressure="0.74"/>
    <point x="189.92" y="173.56" pressure="0.82"/>
    <point x="188.75" y="171.89" pressure="0.9"/>
    <point x="187.14" y="170.65" pressure="0.95"/>
    <point x="185.25" y="169.93" pressure="0.99"/>
    <point x="183.29" y="169.4" pressure="1.0"/>
    <point x="181.43" y="168.59" pressure="0.99"/>
    <point x="179.47" y="168.04" pressure="0.95"/>
    <point x="177.62" y="167.21" pressure="0.9"/>
    <point x="176.01" y="165.98" pressure="0.82"/>
    <point x="174.77" y="164.37" pressure="0.74"/>
  </stroke>
  <stroke id="294" atlas="0" sx="1096" sy="424" w="25" h="16" x="106" y="224" layer="2" colour="#010000" size="4.06">
    <point x="126.5" y="239.5" pressure="0.74"/>
    <point x="125.41" y="237.79" pressure="0.82"/>
    <point x="123.86" y="236.48" pressure="0.9"/>
    <point x="122.77" y="234.76" pressure="0.95"/>
    <point x="121.26" y="233.4" pressure="0.99"/>
    <point x="119.56" y="232.29" pressure="1.0"/>
    <point x="117.77" y="231.34" pressure="0.99"/>
    <point x="115.91" y="230.52" pressure="0.95"/>
    <point x="114.02" y="229.78" pressure="0.9"/>
    <point x="112.11" y="229.09" pressure="0.82"/>
    <point x="110.19" y="228.44" pressure="0.74"/>
  </stroke>
  <stroke id="295" atlas="0" sx="0" sy="424" w="15" h="23" x="182" y="0" layer="2" colour="#D5672A" size="4.06">
    <point x="186.5" y="0.5" pressure="0.74"/>
    <point x="187.72" y="2.12" pressure="0.82"/>
    <point x="189.09" y="3.62" pressure="0.9"/>
    <point x="189.97" y="5.45" pressure="0.95"/>
    <point x="191.02" y="7.19" pressure="0.99"/>
    <point x="191.74" y="9.09" pressure="1.0"/>
    <point x="192.41" y="11.0" pressure="0.99"/>
    <point x="192.85" y="12.98" pressure="0.95"/>
    <point x="193.07" y="15.0" pressure="0.9"/>
    <point x="192.73" y="17.01" pressure="0.82"/>
    <point x="192.86" y="19.03" pressure="0.74"/>
  </stroke>
  <stroke id="296" atlas="0" sx="1835" sy="424" w="11" h="5" x="274" y="0" layer="2" colour="#C87F4E" size="4.06">
    <point x="278.5" y="0.5" pressure="0.91"/>
    <point x="280.49" y="0.12" pressure="0.91"/>
  </stroke>
  <stroke id="297" atlas="0" sx="1713" sy="424" w="5" h="11" x="0" y="195" layer="2" colour="#C18A64" size="4.06">
    <point x="0.5" y="199.5" pressure="0.91"/>
    <point x="0.11" y="201.49" pressure="0.91"/>
  </stroke>
  <stroke id="298" atlas="0" sx="158" sy="424" w="23" h="22" x="10" y="170" layer="2" colour="#C7936A" size="4.06">
    <point x="14.5" y="187.5" pressure="0.74"/>
    <point x="16.48" y="187.06" pressure="0.82"/>
    <point x="18.33" y="186.22" pressure="0.9"/>
    <point x="19.95" y="184.99" pressure="0.95"/>
    <point x="21.57" y="183.77" pressure="0.99"/>
    <point x="23.15" y="182.49" pressure="1.0"/>
    <point x="24.61" y="181.08" pressure="0.99"/>
    <point x="26.01" y="179.61" pressure="0.95"/>
    <point x="27.15" y="177.93" pressure="0.9"/>
    <point x="28.12" y="176.15" pressure="0.82"/>
    <point x="28.96" y="174.31" pressure="0.74"/>
  </stroke>
  <stroke id="299" atlas="0" sx="182" sy="424" w="23" h="22" x="108" y="155" layer="2" colour="#812D20" size="4.06">
    <point x="112.5" y="172.5" pressure="0.74"/>
    <point x="114.45" y="171.93" pressure="0.82"/>
    <point x="116.28" y="171.05" pressure="0.9"/>
    <point x="118.03" y="170.02" pressure="0.95"/>
    <point x="119.63" y="168.78" pressure="0.99"/>
    <point x="121.12" y="167.39" pressure="1.0"/>
    <point x="122.5" y="165.91" pressure="0.99"/>
    <point x="123.81" y="164.36" pressure="0.95"/>
    <point x="125.05" y="162.75" pressure="0.9"/>
    <point x="126.19" y="161.07" pressure="0.82"/>
    <point x="127.21" y="159.32" pressure="0.74"/>
  </stroke>
</painting>
