<?xml version="1.0" encoding="UTF-8"?>
<painting version="1" width="320" height="240" image="painting.png">
  <atlas id="0" file="strokes-0.png"/>
  <stroke id="0" atlas="0" sx="1594" sy="139" w="80" h="71" x="57" y="95" layer="0" colour="#A11D08" size="16.18">
    <point x="67.5" y="155.5" pressure="0.74"/>
    <point x="71.19" y="148.3" pressure="0.82"/>
    <point x="75.17" y="141.26" pressure="0.9"/>
    <point x="80.01" y="134.78" pressure="0.95"/>
    <point x="85.38" y="128.72" pressure="0.99"/>
    <point x="91.1" y="123.0" pressure="1.0"/>
    <point x="96.2" y="116.72" pressure="0.99"/>
    <point x="102.68" y="111.87" pressure="0.95"/>
    <point x="110.25" y="109.04" pressure="0.9"/>
    <point x="118.27" y="107.94" pressure="0.82"/>
    <point x="125.96" y="105.44" pressure="0.74"/>
  </stroke>
  <stroke id="1" atlas="0" sx="496" sy="0" w="79" h="101" x="52" y="11" layer="0" colour="#FFB463" size="16.18">
    <point x="120.5" y="101.5" pressure="0.73"/>
    <point x="113.44" y="97.55" pressure="0.8"/>
    <point x="106.38" y="93.59" pressure="0.86"/>
    <point x="99.48" y="89.37" pressure="0.91"/>
    <point x="93.27" y="84.18" pressure="0.95"/>
    <point x="87.53" y="78.48" pressure="0.98"/>
    <point x="82.47" y="72.17" pressure="1.0"/>
    <point x="78.23" y="65.28" pressure="1.0"/>
    <point x="74.91" y="57.91" pressure="0.98"/>
    <point x="69.78" y="51.66" pressure="0.95"/>
    <point x="65.37" y="44.87" pressure="0.91"/>
    <point x="63.17" y="37.09" pressure="0.86"/>
    <point x="63.11" y="29.0" pressure="0.8"/>
    <point x="65.28" y="21.21" pressure="0.73"/>
  </stroke>
  <stroke id="2" atlas="0" sx="1528" sy="388" w="83" h="24" x="18" y="0" layer="0" colour="#2F1F13" size="16.18">
    <point x="28.5" y="7.5" pressure="0.75"/>
    <point x="36.52" y="8.57" pressure="0.85"/>
    <point x="44.02" y="11.61" pressure="0.93"/>
    <point x="52.02" y="12.75" pressure="0.98"/>
    <point x="60.11" y="12.4" pressure="1.0"/>
    <point x="68.06" y="10.89" pressure="0.98"/>
    <point x="75.82" y="8.63" pressure="0.93"/>
    <point x="83.33" y="5.62" pressure="0.85"/>
    <point x="90.54" y="1.95" pressure="0.75"/>
  </stroke>
  <stroke id="3" atlas="0" sx="1616" sy="227" w="39" h="54" x="281" y="78" layer="0" colour="#C07B4B" size="16.18">
    <point x="291.5" y="88.5" pressure="0.78"/>
    <point x="293.33" y="96.38" pressure="0.91"/>
    <point x="297.01" y="103.59" pressure="0.99"/>
    <point x="302.12" y="109.86" pressure="0.99"/>
    <point x="307.26" y="116.11" pressure="0.91"/>
    <point x="313.72" y="120.98" pressure="0.78"/>
  </stroke>
  <stroke id="4" atlas="0" sx="324" sy="388" w="36" h="31" x="211" y="209" layer="0" colour="#220B05" size="16.18">
    <point x="236.5" y="219.5" pressure="0.81"/>
    <point x="231.74" y="226.04" pressure="0.98"/>
    <point x="226.91" y="232.53" pressure="0.98"/>
    <point x="221.84" y="238.83" pressure="0.81"/>
  </stroke>
  <stroke id="5" atlas="0" sx="691" sy="346" w="93" h="38" x="111" y="0" layer="0" colour="#D16B2F" size="16.18">
    <point x="193.5" y="4.5" pressure="0.74"/>
    <point x="189.9" y="11.74" pressure="0.82"/>
    <point x="184.19" y="17.48" pressure="0.9"/>
    <point x="177.16" y="21.49" pressure="0.95"/>
    <point x="169.62" y="24.41" pressure="0.99"/>
    <point x="161.69" y="26.03" pressure="1.0"/>
    <point x="153.62" y="26.58" pressure="0.99"/>
    <point x="145.54" y="26.29" pressure="0.95"/>
    <point x="137.48" y="25.58" pressure="0.9"/>
    <point x="129.4" y="25.14" pressure="0.82"/>
    <point x="121.31" y="25.3" pressure="0.74"/>
  </stroke>
  <stroke id="6" atlas="0" sx="1717" sy="346" w="99" h="32" x="111" y="30" layer="0" colour="#AB7545" size="16.18">
    <point x="121.5" y="51.5" pressure="0.74"/>
    <point x="129.02" y="48.51" pressure="0.82"/>
    <point x="136.62" y="45.75" pressure="0.9"/>
    <point x="144.42" y="43.61" pressure="0.95"/>
    <point x="152.4" y="42.26" pressure="0.99"/>
    <point x="160.47" y="41.71" pressure="1.0"/>
    <point x="168.56" y="41.97" pressure="0.99"/>
    <point x="176.57" y="43.11" pressure="0.95"/>
    <point x="184.42" y="45.05" pressure="0.9"/>
    <point x="192.07" y="47.68" pressure="0.82"/>
    <point x="199.59" y="50.67" pressure="0.74"/>
  </stroke>
  <stroke id="7" atlas="0" sx="1520" sy="139" w="73" h="72" x="150" y="145" layer="0" colour="#390701" size="16.18">
    <point x="160.5" y="155.5" pressure="0.74"/>
    <point x="168.52" y="156.56" pressure="0.82"/>
    <point x="176.27" y="158.87" pressure="0.9"/>
    <point x="183.02" y="163.33" pressure="0.95"/>
    <point x="190.81" y="165.52" pressure="0.99"/>
    <point x="197.55" y="169.98" pressure="1.0"/>
    <point x="202.84" y="176.11" pressure="0.99"/>
    <point x="206.54" y="183.3" pressure="0.95"/>
    <point x="208.39" y="191.18" pressure="0.9"/>
    <point x="211.18" y="198.77" pressure="0.82"/>
    <point x="212.14" y="206.81" pressure="0.74"/>
  </stroke>
  <stroke id="8" atlas="0" sx="682" sy="0" w="39" h="99" x="39" y="92" layer="0" colour="#831806" size="16.18">
    <point x="67.5" y="180.5" pressure="0.74"/>
    <point x="63.55" y="173.44" pressure="0.82"/>
    <point x="59.87" y="166.23" pressure="0.9"/>
    <point x="56.84" y="158.73" pressure="0.95"/>
    <point x="55.41" y="150.77" pressure="0.99"/>
    <point x="55.03" y="142.69" pressure="1.0"/>
    <point x="52.9" y="134.89" pressure="0.99"/>
    <point x="50.73" y="127.09" pressure="0.95"/>
    <point x="49.92" y="119.04" pressure="0.9"/>
    <point x="50.68" y="110.99" pressure="0.82"/>
    <point x="50.21" y="102.91" pressure="0.74"/>
  </stroke>
  <stroke id="9" atlas="0" sx="223" sy="227" w="66" h="66" x="93" y="0" layer="0" colour="#DBA26E" size="16.18">
    <point x="103.5" y="55.5" pressure="0.75"/>
    <point x="106.09" y="47.84" pressure="0.84"/>
    <point x="109.09" y="40.32" pressure="0.91"/>
    <point x="112.75" y="33.11" pressure="0.97"/>
    <point x="117.17" y="26.33" pressure="1.0"/>
    <point x="122.33" y="20.1" pressure="1.0"/>
    <point x="128.16" y="14.49" pressure="0.97"/>
    <point x="134.61" y="9.61" pressure="0.91"/>
    <point x="141.57" y="5.49" pressure="0.84"/>
    <point x="148.87" y="2.0" pressure="0.75"/>
  </stroke>
  <stroke id="10" atlas="0" sx="744" sy="388" w="31" h="29" x="289" y="129" layer="0" colour="#B4592F" size="16.18">
    <point x="300.5" y="146.5" pressure="0.85"/>
    <point x="308.25" y="144.2" pressure="1.0"/>
    <point x="315.33" y="140.28" pressure="0.85"/>
  </stroke>
  <stroke id="11" atlas="0" sx="476" sy="388" w="26" h="30" x="222" y="0" layer="0" colour="#AA5B2C" size="16.18">
    <point x="236.5" y="18.5" pressure="0.85"/>
    <point x="235.48" y="10.47" pressure="1.0"/>
    <point x="233.38" y="2.66" pressure="0.85"/>
  </stroke>
  <stroke id="12" atlas="0" sx="1562" sy="0" w="28" h="91" x="266" y="0" layer="0" colour="#D78652" size="16.18">
    <point x="281.5" y="0.5" pressure="0.74"/>
    <point x="282.53" y="8.52" pressure="0.82"/>
    <point x="283.27" y="16.58" pressure="0.9"/>
    <point x="281.68" y="24.51" pressure="0.95"/>
    <point x="278.52" y="31.96" pressure="0.99"/>
    <point x="277.76" y="40.01" pressure="1.0"/>
    <point x="279.19" y="47.97" pressure="0.99"/>
    <point x="279.54" y="56.06" pressure="0.95"/>
    <point x="278.9" y="64.12" pressure="0.9"/>
    <point x="277.1" y="72.01" pressure="0.82"/>
    <point x="277.84" y="80.06" pressure="0.74"/>
  </stroke>
  <stroke id="13" atlas="0" sx="1350" sy="294" w="94" h="43" x="168" y="197" layer="0" colour="#250703" size="16.18">
    <point x="178.5" y="238.5" pressure="0.74"/>
    <point x="186.44" y="236.95" pressure="0.82"/>
    <point x="194.37" y="235.34" pressure="0.9"/>
    <point x="202.24" y="233.47" pressure="0.95"/>
    <point x="210.06" y="231.39" pressure="0.99"/>
    <point x="217.93" y="229.54" pressure="1.0"/>
    <point x="225.45" y="226.56" pressure="0.99"/>
    <point x="232.61" y="222.78" pressure="0.95"/>
    <point x="239.28" y="218.2" pressure="0.9"/>
    <point x="245.54" y="213.08" pressure="0.82"/>
    <point x="251.43" y="207.53" pressure="0.74"/>
  </stroke>
  <stroke id="14" atlas="0" sx="228" sy="388" w="47" h="31" x="262" y="209" layer="0" colour="#AF5E2E" size="16.18">
    <point x="298.5" y="219.5" pressure="0.79"/>
    <point x="291.72" y="223.92" pressure="0.94"/>
    <point x="286.51" y="230.1" pressure="1.0"/>
    <point x="279.97" y="234.87" pressure="0.94"/>
    <point x="272.33" y="237.53" pressure="0.79"/>
  </stroke>
  <stroke id="15" atlas="0" sx="1296" sy="227" w="83" h="56" x="237" y="4" layer="0" colour="#C46730" size="16.18">
    <point x="247.5" y="14.5" pressure="0.74"/>
    <point x="254.97" y="17.6" pressure="0.82"/>
    <point x="261.12" y="22.86" pressure="0.9"/>
    <point x="266.13" y="29.21" pressure="0.95"/>
    <point x="272.67" y="33.98" pressure="0.99"/>
    <point x="279.76" y="37.86" pressure="1.0"/>
    <point x="286.93" y="41.61" pressure="0.99"/>
    <point x="293.61" y="46.17" pressure="0.95"/>
    <point x="301.33" y="48.59" pressure="0.9"/>
    <point x="309.41" y="49.02" pressure="0.82"/>
    <point x="317.4" y="47.71" pressure="0.74"/>
  </stroke>
  <stroke id="16" atlas="0" sx="1881" sy="388" w="14" h="23" x="0" y="111" layer="0" colour="#A5663D" size="16.18">
    <point x="2.5" y="122.5" pressure="1.0"/>
  </stroke>
  <stroke id="17" atlas="0" sx="1591" sy="0" w="83" h="89" x="111" y="92" layer="0" colour="#3A0B06" size="16.18">
    <point x="121.5" y="170.5" pressure="0.74"/>
    <point x="125.1" y="163.26" pressure="0.81"/>
    <point x="128.82" y="156.07" pressure="0.87"/>
    <point x="132.51" y="148.87" pressure="0.92"/>
    <point x="135.38" y="141.31" pressure="0.97"/>
    <point x="140.17" y="134.79" pressure="0.99"/>
    <point x="142.77" y="127.13" pressure="1.0"/>
    <point x="147.5" y="120.57" pressure="0.99"/>
    <point x="153.69" y="115.35" pressure="0.97"/>
    <point x="160.74" y="111.38" pressure="0.92"/>
    <point x="168.19" y="108.24" pressure="0.87"/>
    <point x="175.75" y="105.36" pressure="0.81"/>
    <point x="183.18" y="102.16" pressure="0.74"/>
  </stroke>
  <stroke id="18" atlas="0" sx="731" sy="420" w="23" h="15" x="285" y="225" layer="0" colour="#AA6032" size="16.18">
    <point x="296.5" y="236.5" pressure="1.0"/>
  </stroke>
  <stroke id="19" atlas="0" sx="802" sy="0" w="40" h="97" x="16" y="34" layer="0" colour="#A03719" size="16.18">
    <point x="30.5" y="120.5" pressure="0.74"/>
    <point x="28.94" y="112.56" pressure="0.82"/>
    <point x="27.93" y="104.54" pressure="0.9"/>
    <point x="27.56" y="96.45" pressure="0.95"/>
    <point x="28.02" y="88.38" pressure="0.99"/>
    <point x="27.98" y="80.29" pressure="1.0"/>
    <point x="29.85" y="72.41" pressure="0.99"/>
    <point x="32.07" y="64.64" pressure="0.95"/>
    <point x="35.55" y="57.33" pressure="0.9"/>
    <point x="39.8" y="50.45" pressure="0.82"/>
    <point x="45.26" y="44.48" pressure="0.74"/>
  </stroke>
  <stroke id="20" atlas="0" sx="695" sy="139" w="66" h="83" x="0" y="151" layer="0" colour="#673D28" size="16.18">
    <point x="55.5" y="223.5" pressure="0.74"/>
    <point x="49.82" y="217.74" pressure="0.82"/>
    <point x="44.27" y="211.85" pressure="0.9"/>
    <point x="38.93" y="205.78" pressure="0.95"/>
    <point x="33.86" y="199.47" pressure="0.99"/>
    <point x="29.15" y="192.89" pressure="1.0"/>
    <point x="24.62" y="186.19" pressure="0.99"/>
    <point x="20.08" y="179.5" pressure="0.95"/>
    <point x="16.3" y="172.34" pressure="0.9"/>
    <point x="10.72" y="166.49" pressure="0.82"/>
    <point x="4.01" y="161.96" pressure="0.74"/>
  </stroke>
  <stroke id="21" atlas="0" sx="1154" sy="294" w="96" h="44" x="114" y="18" layer="0" colour="#C3966D" size="16.18">
    <point x="124.5" y="32.5" pressure="0.74"/>
    <point x="132.4" y="30.76" pressure="0.82"/>
    <point x="140.41" y="29.65" pressure="0.9"/>
    <point x="148.5" y="29.55" pressure="0.95"/>
    <point x="156.51" y="30.68" pressure="0.99"/>
    <point x="164.31" y="32.84" pressure="1.0"/>
    <point x="171.85" y="35.76" pressure="0.99"/>
    <point x="179.12" y="39.32" pressure="0.95"/>
    <point x="186.11" y="43.4" pressure="0.9"/>
    <point x="192.98" y="47.66" pressure="0.82"/>
    <point x="199.9" y="51.86" pressure="0.74"/>
  </stroke>
  <stroke id="22" atlas="0" sx="567" sy="388" w="101" h="29" x="114" y="174" layer="0" colour="#1C0303" size="16.18">
    <point x="124.5" y="192.5" pressure="0.74"/>
    <point x="132.59" y="192.3" pressure="0.82"/>
    <point x="140.66" y="191.84" pressure="0.9"/>
    <point x="148.72" y="191.06" pressure="0.95"/>
    <point x="156.78" y="190.35" pressure="0.99"/>
    <point x="164.74" y="188.94" pressure="1.0"/>
    <point x="172.27" y="185.97" pressure="0.99"/>
    <point x="180.34" y="185.48" pressure="0.95"/>
    <point x="188.25" y="187.2" pressure="0.9"/>
    <point x="196.32" y="187.71" pressure="0.82"/>
    <point x="204.32" y="186.49" pressure="0.74"/>
  </stroke>
  <stroke id="23" atlas="0" sx="399" sy="0" w="96" h="101" x="171" y="20" layer="0" colour="#EDCCAF" size="16.18">
    <point x="181.5" y="30.5" pressure="0.73"/>
    <point x="188.63" y="34.32" pressure="0.79"/>
    <point x="195.66" y="38.33" pressure="0.85"/>
    <point x="202.49" y="42.66" pressure="0.9"/>
    <point x="208.97" y="47.5" pressure="0.94"/>
    <point x="214.98" y="52.92" pressure="0.97"/>
    <point x="222.07" y="56.82" pressure="0.99"/>
    <point x="228.4" y="61.85" pressure="1.0"/>
    <point x="233.43" y="68.19" pressure="0.99"/>
    <point x="236.28" y="75.76" pressure="0.97"/>
    <point x="239.93" y="82.98" pressure="0.94"/>
    <point x="243.91" y="90.02" pressure="0.9"/>
    <point x="248.11" y="96.94" pressure="0.85"/>
    <point x="252.33" y="103.84" pressure="0.79"/>
    <point x="256.46" y="110.79" pressure="0.73"/>
  </stroke>
  <stroke id="24" atlas="0" sx="188" sy="294" w="44" h="49" x="0" y="190" layer="0" colour="#F8C390" size="16.18">
    <point x="33.5" y="228.5" pressure="0.78"/>
    <point x="27.09" y="223.57" pressure="0.91"/>
    <point x="21.17" y="218.05" pressure="0.99"/>
    <point x="14.32" y="213.75" pressure="0.99"/>
    <point x="9.13" y="207.54" pressure="0.91"/>
    <point x="5.4" y="200.36" pressure="0.78"/>
  </stroke>
  <stroke id="25" atlas="0" sx="1070" sy="139" w="75" h="76" x="211" y="115" layer="0" colour="#98542C" size="16.18">
    <point x="275.5" y="125.5" pressure="0.74"/>
    <point x="267.42" y="125.96" pressure="0.82"/>
    <point x="259.84" y="128.77" pressure="0.9"/>
    <point x="253.34" y="133.59" pressure="0.95"/>
    <point x="247.98" y="139.65" pressure="0.99"/>
    <point x="243.96" y="146.67" pressure="1.0"/>
    <point x="239.43" y="153.37" pressure="0.99"/>
    <point x="234.83" y="160.03" pressure="0.95"/>
    <point x="229.63" y="166.22" pressure="0.9"/>
    <point x="225.3" y="173.06" pressure="0.82"/>
    <point x="222.03" y="180.45" pressure="0.74"/>
  </stroke>
  <stroke id="26" atlas="0" sx="798" sy="388" w="18" h="29" x="0" y="143" layer="0" colour="#AE7045" size="16.18">
    <point x="6.5" y="154.5" pressure="0.91"/>
    <point x="1.54" y="160.89" pressure="0.91"/>
  </stroke>
  <stroke id="27" atlas="0" sx="66" sy="0" w="36" h="136" x="202" y="0" layer="0" colour="#8F2B16" size="16.18">
    <point x="217.5" y="125.5" pressure="0.73"/>
    <point x="216.26" y="117.51" pressure="0.78"/>
    <point x="213.54" y="109.89" pressure="0.83"/>
    <point x="212.85" y="101.83" pressure="0.88"/>
    <point x="213.68" y="93.78" pressure="0.92"/>
    <point x="215.44" y="85.88" pressure="0.96"/>
    <point x="217.82" y="78.15" pressure="0.98"/>
    <point x="220.48" y="70.51" pressure="0.99"/>
    <point x="223.15" y="62.88" pressure="1.0"/>
    <point x="225.18" y="55.04" pressure="0.99"/>
    <point x="226.13" y="47.01" pressure="0.98"/>
    <point x="224.82" y="39.03" pressure="0.96"/>
    <point x="221.17" y="31.81" pressure="0.92"/>
    <point x="218.81" y="24.07" pressure="0.88"/>
    <point x="217.05" y="16.17" pressure="0.83"/>
    <point x="216.66" y="8.09" pressure="0.78"/>
    <point x="217.67" y="0.06" pressure="0.73"/>
  </stroke>
  <stroke id="28" atlas="0" sx="1865" sy="388" w="15" h="23" x="0" y="121" layer="0" colour="#DA8C55" size="16.18">
    <point x="3.5" y="132.5" pressure="1.0"/>
  </stroke>
  <stroke id="29" atlas="0" sx="1874" sy="0" w="62" h="88" x="248" y="152" layer="0" colour="#B4572A" size="16.18">
    <point x="299.5" y="162.5" pressure="0.74"/>
    <point x="294.0" y="168.43" pressure="0.82"/>
    <point x="287.99" y="173.85" pressure="0.9"/>
    <point x="281.84" y="179.1" pressure="0.95"/>
    <point x="276.97" y="185.56" pressure="0.99"/>
    <point x="273.82" y="193.01" pressure="1.0"/>
    <point x="271.22" y="200.67" pressure="0.99"/>
    <point x="268.07" y="208.13" pressure="0.95"/>
    <point x="265.36" y="215.75" pressure="0.9"/>
    <point x="262.41" y="223.28" pressure="0.82"/>
    <point x="258.64" y="230.44" pressure="0.74"/>
  </stroke>
  <stroke id="30" atlas="0" sx="1675" sy="139" w="97" h="70" x="19" y="0" layer="0" colour="#954D24" size="16.18">
    <point x="29.5" y="59.5" pressure="0.74"/>
    <point x="37.42" y="57.83" pressure="0.81"/>
    <point x="45.08" y="55.23" pressure="0.87"/>
    <point x="52.73" y="52.6" pressure="0.92"/>
    <point x="60.44" y="50.16" pressure="0.97"/>
    <point x="67.61" y="46.41" pressure="0.99"/>
    <point x="74.39" y="42.0" pressure="1.0"/>
    <point x="79.42" y="35.67" pressure="0.99"/>
    <point x="83.94" y="28.95" pressure="0.97"/>
    <point x="88.55" y="22.31" pressure="0.92"/>
    <point x="93.95" y="16.28" pressure="0.87"/>
    <point x="99.61" y="10.5" pressure="0.81"/>
    <point x="105.7" y="5.18" pressure="0.74"/>
  </stroke>
  <stroke id="31" atlas="0" sx="1380" sy="227" w="138" h="55" x="57" y="52" layer="0" colour="#D28637" size="16.18">
    <point x="184.5" y="96.5" pressure="0.73"/>
    <point x="177.26" y="92.89" pressure="0.78"/>
    <point x="169.51" y="90.57" pressure="0.83"/>
    <point x="161.76" y="88.24" pressure="0.88"/>
    <point x="153.89" y="86.38" pressure="0.92"/>
    <point x="145.92" y="84.97" pressure="0.96"/>
    <point x="137.88" y="84.12" pressure="0.98"/>
    <point x="129.79" y="84.04" pressure="0.99"/>
    <point x="121.73" y="84.72" pressure="1.0"/>
    <point x="113.76" y="86.13" pressure="0.99"/>
    <point x="105.87" y="87.91" pressure="0.98"/>
    <point x="97.78" y="87.64" pressure="0.96"/>
    <point x="90.2" y="84.83" pressure="0.92"/>
    <point x="83.26" y="80.67" pressure="0.88"/>
    <point x="77.03" y="75.51" pressure="0.83"/>
    <point x="71.83" y="69.31" pressure="0.78"/>
    <point x="67.74" y="62.33" pressure="0.73"/>
  </stroke>
  <stroke id="32" atlas="0" sx="833" sy="139" w="28" h="81" x="0" y="0" layer="0" colour="#342113" size="16.18">
    <point x="1.5" y="5.5" pressure="0.75"/>
    <point x="5.79" y="12.36" pressure="0.84"/>
    <point x="8.32" y="20.04" pressure="0.91"/>
    <point x="12.62" y="26.9" pressure="0.97"/>
    <point x="15.67" y="34.39" pressure="1.0"/>
    <point x="16.49" y="42.44" pressure="1.0"/>
    <point x="15.32" y="50.44" pressure="0.97"/>
    <point x="12.62" y="58.07" pressure="0.91"/>
    <point x="7.72" y="64.5" pressure="0.84"/>
    <point x="2.18" y="70.4" pressure="0.75"/>
  </stroke>
  <stroke id="33" atlas="0" sx="1053" sy="420" w="23" h="13" x="3" y="227" layer="0" colour="#D4AE89" size="16.18">
    <point x="14.5" y="238.5" pressure="1.0"/>
  </stroke>
  <stroke id="34" atlas="0" sx="946" sy="346" w="99" h="37" x="114" y="104" layer="0" colour="#CCAA98" size="16.18">
    <point x="124.5" y="114.5" pressure="0.74"/>
    <point x="131.9" y="117.77" pressure="0.82"/>
    <point x="139.38" y="120.86" pressure="0.9"/>
    <point x="147.02" y="123.52" pressure="0.95"/>
    <point x="154.79" y="125.75" pressure="0.99"/>
    <point x="162.69" y="127.51" pressure="1.0"/>
    <point x="170.69" y="128.72" pressure="0.99"/>
    <point x="178.75" y="129.33" pressure="0.95"/>
    <point x="186.84" y="129.73" pressure="0.9"/>
    <point x="194.8" y="128.32" pressure="0.82"/>
    <point x="202.34" y="125.38" pressure="0.74"/>
  </stroke>
  <stroke id="35" atlas="0" sx="554" sy="346" w="97" h="39" x="140" y="139" layer="0" colour="#3C0803" size="16.18">
    <point x="150.5" y="149.5" pressure="0.74"/>
    <point x="158.22" y="151.93" pressure="0.82"/>
    <point x="166.06" y="153.9" pressure="0.9"/>
    <point x="173.45" y="157.19" pressure="0.95"/>
    <point x="180.18" y="161.68" pressure="0.99"/>
    <point x="187.97" y="163.87" pressure="1.0"/>
    <point x="196.06" y="164.08" pressure="0.99"/>
    <point x="203.8" y="161.73" pressure="0.95"/>
    <point x="211.89" y="161.83" pressure="0.9"/>
    <point x="219.75" y="163.73" pressure="0.82"/>
    <point x="226.75" y="167.79" pressure="0.74"/>
  </stroke>
  <stroke id="36" atlas="0" sx="1152" sy="346" w="100" h="35" x="107" y="81" layer="0" colour="#BB6D2B" size="16.18">
    <point x="196.5" y="91.5" pressure="0.74"/>
    <point x="188.87" y="94.2" pressure="0.82"/>
    <point x="180.82" y="94.98" pressure="0.9"/>
    <point x="172.76" y="95.64" pressure="0.95"/>
    <point x="164.68" y="96.08" pressure="0.99"/>
    <point x="156.67" y="97.22" pressure="1.0"/>
    <point x="149.31" y="100.56" pressure="0.99"/>
    <point x="141.72" y="103.39" pressure="0.95"/>
    <point x="133.73" y="104.65" pressure="0.9"/>
    <point x="125.65" y="104.87" pressure="0.82"/>
    <point x="117.59" y="104.1" pressure="0.74"/>
  </stroke>
  <stroke id="37" atlas="0" sx="379" sy="388" w="63" h="30" x="257" y="210" layer="0" colour="#B16C3E" size="16.18">
    <point x="267.5" y="230.5" pressure="0.76"/>
    <point x="275.18" y="233.05" pressure="0.87"/>
    <point x="283.27" y="233.08" pressure="0.95"/>
    <point x="291.27" y="234.27" pressure="0.99"/>
    <point x="299.33" y="233.54" pressure="0.99"/>
    <point x="306.91" y="230.71" pressure="0.95"/>
    <point x="313.73" y="226.37" pressure="0.87"/>
    <point x="319.57" y="220.76" pressure="0.76"/>
  </stroke>
  <stroke id="38" atlas="0" sx="817" sy="388" w="18" h="29" x="0" y="86" layer="0" colour="#BF7341" size="16.18">
    <point x="6.5" y="103.5" pressure="0.91"/>
    <point x="1.81" y="96.91" pressure="0.91"/>
  </stroke>
  <stroke id="39" atlas="0" sx="1497" sy="346" w="22" h="35" x="298" y="172" layer="0" colour="#88421E" size="16.18">
    <point x="309.5" y="183.5" pressure="0.85"/>
    <point x="313.26" y="190.66" pressure="1.0"/>
    <point x="319.01" y="196.35" pressure="0.85"/>
  </stroke>
  <stroke id="40" atlas="0" sx="1711" sy="0" w="33" h="89" x="287" y="0" layer="0" colour="#D18B5A" size="16.18">
    <point x="297.5" y="0.5" pressure="0.74"/>
    <point x="298.44" y="8.53" pressure="0.82"/>
    <point x="301.3" y="16.1" pressure="0.9"/>
    <point x="303.84" y="23.78" pressure="0.95"/>
    <point x="305.86" y="31.62" pressure="0.99"/>
    <point x="308.04" y="39.41" pressure="1.0"/>
    <point x="311.23" y="46.84" pressure="0.99"/>
    <point x="313.43" y="54.63" pressure="0.95"/>
    <point x="313.36" y="62.72" pressure="0.9"/>
    <point x="312.91" y="70.8" pressure="0.82"/>
    <point x="312.34" y="78.87" pressure="0.74"/>
  </stroke>
  <stroke id="41" atlas="0" sx="1502" sy="0" w="59" h="91" x="46" y="10" layer="0" colour="#C63113" size="16.18">
    <point x="56.5" y="90.5" pressure="0.74"/>
    <point x="57.17" y="82.44" pressure="0.82"/>
    <point x="58.79" y="74.51" pressure="0.9"/>
    <point x="62.03" y="67.1" pressure="0.95"/>
    <point x="66.66" y="60.46" pressure="0.99"/>
    <point x="71.83" y="54.24" pressure="1.0"/>
    <point x="77.4" y="48.38" pressure="0.99"/>
    <point x="81.47" y="41.39" pressure="0.95"/>
    <point x="85.41" y="34.32" pressure="0.9"/>
    <point x="89.78" y="27.51" pressure="0.82"/>
    <point x="94.29" y="20.8" pressure="0.74"/>
  </stroke>
  <stroke id="42" atlas="0" sx="1253" sy="346" w="100" h="35" x="109" y="33" layer="0" colour="#D99A61" size="16.18">
    <point x="119.5" y="43.5" pressure="0.74"/>
    <point x="127.56" y="44.17" pressure="0.82"/>
    <point x="135.64" y="44.55" pressure="0.9"/>
    <point x="143.73" y="44.84" pressure="0.95"/>
    <point x="151.81" y="45.26" pressure="0.99"/>
    <point x="159.87" y="45.91" pressure="1.0"/>
    <point x="167.88" y="47.03" pressure="0.99"/>
    <point x="175.79" y="48.72" pressure="0.95"/>
    <point x="183.56" y="50.98" pressure="0.9"/>
    <point x="191.15" y="53.79" pressure="0.82"/>
    <point x="198.53" y="57.1" pressure="0.74"/>
  </stroke>
  <stroke id="43" atlas="0" sx="625" sy="420" w="30" h="16" x="21" y="224" layer="0" colour="#E2B991" size="16.18">
    <point x="39.5" y="235.5" pressure="0.91"/>
    <point x="32.31" y="239.2" pressure="0.91"/>
  </stroke>
  <stroke id="44" atlas="0" sx="1286" sy="0" w="52" h="94" x="25" y="92" layer="0" colour="#B82F12" size="16.18">
    <point x="66.5" y="102.5" pressure="0.74"/>
    <point x="63.37" y="109.96" pressure="0.82"/>
    <point x="59.72" y="117.18" pressure="0.9"/>
    <point x="55.65" y="124.17" pressure="0.95"/>
    <point x="51.51" y="131.12" pressure="0.99"/>
    <point x="48.22" y="138.51" pressure="1.0"/>
    <point x="43.12" y="144.79" pressure="0.99"/>
    <point x="39.51" y="152.03" pressure="0.95"/>
    <point x="36.95" y="159.71" pressure="0.9"/>
    <point x="36.07" y="167.75" pressure="0.82"/>
    <point x="36.75" y="175.81" pressure="0.74"/>
  </stroke>
  <stroke id="45" atlas="0" sx="0" sy="227" w="136" h="66" x="28" y="163" layer="0" colour="#360702" size="16.18">
    <point x="153.5" y="214.5" pressure="0.73"/>
    <point x="145.41" y="214.77" pressure="0.78"/>
    <point x="137.33" y="214.87" pressure="0.83"/>
    <point x="129.24" y="214.97" pressure="0.88"/>
    <point x="121.16" y="215.49" pressure="0.92"/>
    <point x="113.13" y="216.48" pressure="0.96"/>
    <point x="105.06" y="216.99" pressure="0.98"/>
    <point x="97.12" y="215.42" pressure="0.99"/>
    <point x="89.88" y="211.81" pressure="1.0"/>
    <point x="82.78" y="207.93" pressure="0.99"/>
    <point x="75.72" y="203.98" pressure="0.98"/>
    <point x="68.88" y="199.67" pressure="0.96"/>
    <point x="61.92" y="195.54" pressure="0.92"/>
    <point x="55.37" y="190.79" pressure="0.88"/>
    <point x="49.2" y="185.55" pressure="0.83"/>
    <point x="43.43" y="179.88" pressure="0.78"/>
    <point x="38.06" y="173.83" pressure="0.73"/>
  </stroke>
  <stroke id="46" atlas="0" sx="843" sy="0" w="37" h="97" x="65" y="94" layer="0" colour="#5D0C04" size="16.18">
    <point x="86.5" y="180.5" pressure="0.74"/>
    <point x="83.27" y="173.08" pressure="0.82"/>
    <point x="80.35" y="165.54" pressure="0.9"/>
    <point x="78.06" y="157.78" pressure="0.95"/>
    <point x="76.69" y="149.81" pressure="0.99"/>
    <point x="76.76" y="141.72" pressure="1.0"/>
    <point x="78.7" y="133.86" pressure="0.99"/>
    <point x="82.21" y="126.57" pressure="0.95"/>
    <point x="86.64" y="119.81" pressure="0.9"/>
    <point x="90.15" y="112.52" pressure="0.82"/>
    <point x="91.85" y="104.61" pressure="0.74"/>
  </stroke>
  <stroke id="47" atlas="0" sx="1928" sy="294" w="25" h="42" x="295" y="77" layer="0" colour="#AE754B" size="16.18">
    <point x="305.5" y="87.5" pressure="0.81"/>
    <point x="310.1" y="94.15" pressure="0.98"/>
    <point x="312.67" y="101.82" pressure="0.98"/>
    <point x="317.44" y="108.36" pressure="0.81"/>
  </stroke>
  <stroke id="48" atlas="0" sx="722" sy="0" w="37" h="99" x="106" y="93" layer="0" colour="#380C06" size="16.18">
    <point x="132.5" y="181.5" pressure="0.74"/>
    <point x="131.88" y="173.43" pressure="0.82"/>
    <point x="130.15" y="165.53" pressure="0.9"/>
    <point x="128.46" y="157.62" pressure="0.95"/>
    <point x="128.09" y="149.54" pressure="0.99"/>
    <point x="127.57" y="141.46" pressure="1.0"/>
    <point x="126.08" y="133.51" pressure="0.99"/>
    <point x="126.58" y="125.44" pressure="0.95"/>
    <point x="124.77" y="117.55" pressure="0.9"/>
    <point x="121.27" y="110.26" pressure="0.82"/>
    <point x="116.68" y="103.6" pressure="0.74"/>
  </stroke>
  <stroke id="49" atlas="0" sx="1763" sy="294" w="59" h="42" x="190" y="0" layer="0" colour="#B46131" size="16.18">
    <point x="238.5" y="31.5" pressure="0.77"/>
    <point x="231.79" y="26.99" pressure="0.89"/>
    <point x="224.58" y="23.3" pressure="0.97"/>
    <point x="217.64" y="19.15" pressure="1.0"/>
    <point x="212.19" y="13.17" pressure="0.97"/>
    <point x="207.19" y="6.81" pressure="0.89"/>
    <point x="200.79" y="1.86" pressure="0.77"/>
  </stroke>
  <stroke id="50" atlas="0" sx="1929" sy="346" w="100" h="31" x="122" y="187" layer="0" colour="#090100" size="16.18">
    <point x="132.5" y="197.5" pressure="0.74"/>
    <point x="140.37" y="199.38" pressure="0.82"/>
    <point x="148.04" y="201.94" pressure="0.9"/>
    <point x="155.76" y="204.37" pressure="0.95"/>
    <point x="163.68" y="206.02" pressure="0.99"/>
    <point x="171.76" y="206.48" pressure="1.0"/>
    <point x="179.83" y="205.96" pressure="0.99"/>
    <point x="187.89" y="205.3" pressure="0.95"/>
    <point x="195.92" y="204.26" pressure="0.9"/>
    <point x="203.79" y="202.42" pressure="0.82"/>
    <point x="211.41" y="199.68" pressure="0.74"/>
  </stroke>
  <stroke id="51" atlas="0" sx="290" sy="227" w="50" h="66" x="0" y="0" layer="0" colour="#422B1A" size="16.18">
    <point x="39.5" y="10.5" pressure="0.76"/>
    <point x="36.55" y="18.03" pressure="0.87"/>
    <point x="32.83" y="25.22" pressure="0.95"/>
    <point x="28.38" y="31.98" pressure="0.99"/>
    <point x="23.35" y="38.31" pressure="0.99"/>
    <point x="17.82" y="44.21" pressure="0.95"/>
    <point x="12.01" y="49.85" pressure="0.87"/>
    <point x="5.94" y="55.19" pressure="0.76"/>
  </stroke>
  <stroke id="52" atlas="0" sx="1477" sy="0" w="24" h="92" x="296" y="148" layer="0" colour="#85431F" size="16.18">
    <point x="317.5" y="236.5" pressure="0.74"/>
    <point x="313.41" y="229.52" pressure="0.82"/>
    <point x="310.74" y="221.88" pressure="0.9"/>
    <point x="308.02" y="214.26" pressure="0.95"/>
    <point x="307.76" y="206.18" pressure="0.99"/>
    <point x="309.28" y="198.23" pressure="1.0"/>
    <point x="309.99" y="190.17" pressure="0.99"/>
    <point x="313.07" y="182.69" pressure="0.95"/>
    <point x="314.61" y="174.75" pressure="0.9"/>
    <point x="316.47" y="166.88" pressure="0.82"/>
    <point x="317.97" y="158.93" pressure="0.74"/>
  </stroke>
  <stroke id="53" atlas="0" sx="1313" sy="139" w="127" h="74" x="175" y="136" layer="0" colour="#7A5D48" size="16.18">
    <point x="185.5" y="186.5" pressure="0.73"/>
    <point x="192.33" y="190.84" pressure="0.78"/>
    <point x="200.09" y="193.11" pressure="0.83"/>
    <point x="208.11" y="194.18" pressure="0.88"/>
    <point x="215.54" y="197.37" pressure="0.92"/>
    <point x="223.58" y="198.25" pressure="0.96"/>
    <point x="231.6" y="197.14" pressure="0.98"/>
    <point x="239.12" y="194.16" pressure="0.99"/>
    <point x="246.32" y="190.47" pressure="1.0"/>
    <point x="253.2" y="186.21" pressure="0.99"/>
    <point x="259.94" y="181.74" pressure="0.98"/>
    <point x="267.42" y="178.67" pressure="0.96"/>
    <point x="274.02" y="173.99" pressure="0.92"/>
    <point x="278.83" y="167.49" pressure="0.88"/>
    <point x="282.56" y="160.31" pressure="0.83"/>
    <point x="287.09" y="153.6" pressure="0.78"/>
    <point x="291.5" y="146.82" pressure="0.73"/>
  </stroke>
  <stroke id="54" atlas="0" sx="626" sy="139" w="68" h="83" x="158" y="98" layer="0" colour="#4F2113" size="16.18">
    <point x="215.5" y="170.5" pressure="0.74"/>
    <point x="214.02" y="162.55" pressure="0.82"/>
    <point x="211.58" y="154.83" pressure="0.9"/>
    <point x="207.27" y="147.99" pressure="0.95"/>
    <point x="201.89" y="141.94" pressure="0.99"/>
    <point x="198.09" y="134.8" pressure="1.0"/>
    <point x="192.49" y="128.96" pressure="0.99"/>
    <point x="188.91" y="121.71" pressure="0.95"/>
    <point x="183.3" y="115.88" pressure="0.9"/>
    <point x="176.38" y="111.69" pressure="0.82"/>
    <point x="168.76" y="108.97" pressure="0.74"/>
  </stroke>
  <stroke id="55" atlas="0" sx="100" sy="388" w="66" h="31" x="150" y="0" layer="0" colour="#B05B2B" size="16.18">
    <point x="205.5" y="20.5" pressure="0.77"/>
    <point x="198.09" y="17.25" pressure="0.89"/>
    <point x="190.91" y="13.53" pressure="0.97"/>
    <point x="183.72" y="9.81" pressure="1.0"/>
    <point x="176.44" y="6.28" pressure="0.97"/>
    <point x="168.83" y="3.53" pressure="0.89"/>
    <point x="161.11" y="1.13" pressure="0.77"/>
  </stroke>
  <stroke id="56" atlas="0" sx="1881" sy="294" w="46" h="42" x="179" y="198" layer="0" colour="#BC3011" size="16.18">
    <point x="214.5" y="208.5" pressure="0.78"/>
    <point x="211.59" y="216.05" pressure="0.91"/>
    <point x="207.38" y="222.96" pressure="0.99"/>
    <point x="202.23" y="229.19" pressure="0.99"/>
    <point x="196.34" y="234.74" pressure="0.91"/>
    <point x="189.91" y="239.65" pressure="0.78"/>
  </stroke>
  <stroke id="57" atlas="0" sx="1221" sy="139" w="67" h="75" x="2" y="88" layer="0" colour="#A1280F" size="16.18">
    <point x="58.5" y="98.5" pressure="0.74"/>
    <point x="50.65" y="100.44" pressure="0.82"/>
    <point x="42.61" y="101.37" pressure="0.9"/>
    <point x="34.97" y="104.03" pressure="0.95"/>
    <point x="28.18" y="108.43" pressure="0.99"/>
    <point x="22.46" y="114.15" pressure="1.0"/>
    <point x="18.15" y="121.0" pressure="0.99"/>
    <point x="16.07" y="128.82" pressure="0.95"/>
    <point x="16.05" y="136.91" pressure="0.9"/>
    <point x="14.57" y="144.86" pressure="0.82"/>
    <point x="12.95" y="152.79" pressure="0.74"/>
  </stroke>
  <stroke id="58" atlas="0" sx="1937" sy="0" w="53" h="88" x="91" y="152" layer="0" colour="#7B2210" size="16.18">
    <point x="105.5" y="162.5" pressure="0.74"/>
    <point x="103.26" y="170.28" pressure="0.82"/>
    <point x="102.43" y="178.32" pressure="0.9"/>
    <point x="103.38" y="186.36" pressure="0.95"/>
    <point x="106.66" y="193.75" pressure="0.99"/>
    <point x="110.33" y="200.96" pressure="1.0"/>
    <point x="113.58" y="208.37" pressure="0.99"/>
    <point x="115.9" y="216.12" pressure="0.95"/>
    <point x="120.4" y="222.84" pressure="0.9"/>
    <point x="126.73" y="227.88" pressure="0.82"/>
    <point x="133.2" y="232.73" pressure="0.74"/>
  </stroke>
  <stroke id="59" atlas="0" sx="1047" sy="0" w="39" h="96" x="182" y="86" layer="0" colour="#AB9079" size="16.18">
    <point x="192.5" y="171.5" pressure="0.74"/>
    <point x="198.15" y="165.71" pressure="0.82"/>
    <point x="202.85" y="159.12" pressure="0.9"/>
    <point x="205.65" y="151.53" pressure="0.95"/>
    <point x="208.4" y="143.92" pressure="0.99"/>
    <point x="209.34" y="135.89" pressure="1.0"/>
    <point x="208.29" y="127.87" pressure="0.99"/>
    <point x="204.85" y="120.54" pressure="0.95"/>
    <point x="203.52" y="112.56" pressure="0.9"/>
    <point x="204.34" y="104.52" pressure="0.82"/>
    <point x="206.65" y="96.76" pressure="0.74"/>
  </stroke>
  <stroke id="60" atlas="0" sx="1251" sy="294" w="62" h="44" x="0" y="196" layer="0" colour="#EBC197" size="16.18">
    <point x="51.5" y="233.5" pressure="0.76"/>
    <point x="45.08" y="228.58" pressure="0.87"/>
    <point x="38.36" y="224.07" pressure="0.95"/>
    <point x="31.1" y="220.49" pressure="0.99"/>
    <point x="24.41" y="215.95" pressure="0.99"/>
    <point x="17.13" y="212.42" pressure="0.95"/>
    <point x="9.28" y="210.48" pressure="0.87"/>
    <point x="2.0" y="206.95" pressure="0.76"/>
  </stroke>
  <stroke id="61" atlas="0" sx="1817" sy="346" w="98" h="32" x="208" y="66" layer="0" colour="#E1864D" size="16.18">
    <point x="295.5" y="77.5" pressure="0.74"/>
    <point x="287.43" y="78.08" pressure="0.82"/>
    <point x="279.44" y="79.32" pressure="0.9"/>
    <point x="271.57" y="81.19" pressure="0.95"/>
    <point x="263.5" y="81.78" pressure="0.99"/>
    <point x="255.96" y="84.72" pressure="1.0"/>
    <point x="248.05" y="86.42" pressure="0.99"/>
    <point x="239.97" y="86.06" pressure="0.95"/>
    <point x="232.14" y="84.0" pressure="0.9"/>
    <point x="224.57" y="81.16" pressure="0.82"/>
    <point x="218.26" y="76.09" pressure="0.74"/>
  </stroke>
  <stroke id="62" atlas="0" sx="373" sy="0" w="25" h="102" x="214" y="97" layer="0" colour="#C23011" size="16.18">
    <point x="228.5" y="107.5" pressure="0.74"/>
    <point x="228.39" y="115.59" pressure="0.82"/>
    <point x="227.76" y="123.65" pressure="0.9"/>
    <point x="226.54" y="131.65" pressure="0.95"/>
    <point x="225.66" y="139.7" pressure="0.99"/>
    <point x="225.78" y="147.78" pressure="1.0"/>
    <point x="226.47" y="155.84" pressure="0.99"/>
    <point x="227.49" y="163.87" pressure="0.95"/>
    <point x="227.76" y="171.96" pressure="0.9"/>
    <point x="228.45" y="180.02" pressure="0.82"/>
    <point x="228.66" y="188.1" pressure="0.74"/>
  </stroke>
  <stroke id="63" atlas="0" sx="872" sy="420" w="23" h="14" x="231" y="226" layer="0" colour="#9A562F" size="16.18">
    <point x="242.5" y="237.5" pressure="1.0"/>
  </stroke>
  <stroke id="64" atlas="0" sx="1056" sy="294" w="97" h="44" x="133" y="8" layer="0" colour="#F2D5B9" size="16.18">
    <point x="143.5" y="19.5" pressure="0.74"/>
    <point x="151.59" y="19.34" pressure="0.82"/>
    <point x="159.68" y="19.41" pressure="0.9"/>
    <point x="167.76" y="19.86" pressure="0.95"/>
    <point x="175.69" y="21.45" pressure="0.99"/>
    <point x="183.39" y="23.94" pressure="1.0"/>
    <point x="191.06" y="26.51" pressure="0.99"/>
    <point x="198.59" y="29.46" pressure="0.95"/>
    <point x="205.92" y="32.88" pressure="0.9"/>
    <point x="212.96" y="36.87" pressure="0.82"/>
    <point x="219.63" y="41.44" pressure="0.74"/>
  </stroke>
  <stroke id="65" atlas="0" sx="74" sy="139" w="58" h="87" x="243" y="140" layer="0" colour="#9B5229" size="16.18">
    <point x="290.5" y="216.5" pressure="0.74"/>
    <point x="284.96" y="210.6" pressure="0.82"/>
    <point x="280.57" y="203.81" pressure="0.9"/>
    <point x="274.86" y="198.08" pressure="0.95"/>
    <point x="267.73" y="194.25" pressure="0.99"/>
    <point x="261.82" y="188.73" pressure="1.0"/>
    <point x="257.34" y="182.0" pressure="0.99"/>
    <point x="255.02" y="174.24" pressure="0.95"/>
    <point x="254.2" y="166.2" pressure="0.9"/>
    <point x="254.88" y="158.13" pressure="0.82"/>
    <point x="257.02" y="150.33" pressure="0.74"/>
  </stroke>
  <stroke id="66" atlas="0" sx="576" sy="0" w="38" h="100" x="14" y="45" layer="0" colour="#A55530" size="16.18">
    <point x="24.5" y="134.5" pressure="0.74"/>
    <point x="26.84" y="126.76" pressure="0.82"/>
    <point x="28.48" y="118.83" pressure="0.9"/>
    <point x="29.7" y="110.84" pressure="0.95"/>
    <point x="30.83" y="102.83" pressure="0.99"/>
    <point x="32.21" y="94.85" pressure="1.0"/>
    <point x="34.01" y="86.97" pressure="0.99"/>
    <point x="36.39" y="79.24" pressure="0.95"/>
    <point x="36.88" y="71.16" pressure="0.9"/>
    <point x="39.06" y="63.37" pressure="0.82"/>
    <point x="41.88" y="55.79" pressure="0.74"/>
  </stroke>
  <stroke id="67" atlas="0" sx="1519" sy="227" w="96" h="55" x="128" y="115" layer="0" colour="#3D190D" size="16.18">
    <point x="213.5" y="159.5" pressure="0.74"/>
    <point x="209.96" y="152.23" pressure="0.81"/>
    <point x="204.7" y="146.08" pressure="0.88"/>
    <point x="198.95" y="140.39" pressure="0.94"/>
    <point x="193.23" y="134.66" pressure="0.98"/>
    <point x="186.33" y="130.44" pressure="1.0"/>
    <point x="178.5" y="128.43" pressure="1.0"/>
    <point x="170.5" y="127.2" pressure="0.98"/>
    <point x="162.44" y="126.58" pressure="0.94"/>
    <point x="154.35" y="126.24" pressure="0.88"/>
    <point x="146.27" y="125.91" pressure="0.81"/>
    <point x="138.19" y="125.42" pressure="0.74"/>
  </stroke>
  <stroke id="68" atlas="0" sx="1146" sy="139" w="74" h="76" x="179" y="164" layer="0" colour="#AB2D10" size="16.18">
    <point x="242.5" y="174.5" pressure="0.74"/>
    <point x="236.31" y="179.7" pressure="0.82"/>
    <point x="231.18" y="185.97" pressure="0.9"/>
    <point x="226.73" y="192.72" pressure="0.95"/>
    <point x="222.25" y="199.45" pressure="0.99"/>
    <point x="217.71" y="206.15" pressure="1.0"/>
    <point x="213.48" y="213.05" pressure="0.99"/>
    <point x="208.28" y="219.24" pressure="0.95"/>
    <point x="202.46" y="224.87" pressure="0.9"/>
    <point x="196.15" y="229.93" pressure="0.82"/>
    <point x="189.44" y="234.44" pressure="0.74"/>
  </stroke>
  <stroke id="69" atlas="0" sx="1773" sy="227" w="110" h="51" x="122" y="33" layer="0" colour="#BE8655" size="16.18">
    <point x="132.5" y="43.5" pressure="0.74"/>
    <point x="140.59" y="43.72" pressure="0.81"/>
    <point x="148.67" y="44.08" pressure="0.87"/>
    <point x="156.74" y="44.65" pressure="0.92"/>
    <point x="164.77" y="45.61" pressure="0.97"/>
    <point x="172.72" y="47.13" pressure="0.99"/>
    <point x="180.54" y="49.2" pressure="1.0"/>
    <point x="188.19" y="51.83" pressure="0.99"/>
    <point x="195.64" y="54.97" pressure="0.97"/>
    <point x="202.92" y="58.51" pressure="0.92"/>
    <point x="209.93" y="62.55" pressure="0.87"/>
    <point x="216.14" y="67.74" pressure="0.81"/>
    <point x="221.44" y="73.85" pressure="0.74"/>
  </stroke>
  <stroke id="70" atlas="0" sx="503" sy="388" w="18" h="30" x="0" y="176" layer="0" colour="#B77F57" size="16.18">
    <point x="6.5" y="187.5" pressure="0.91"/>
    <point x="2.87" y="194.73" pressure="0.91"/>
  </stroke>
  <stroke id="71" atlas="0" sx="100" sy="346" w="93" h="41" x="3" y="0" layer="0" colour="#402A19" size="16.18">
    <point x="13.5" y="5.5" pressure="0.74"/>
    <point x="18.89" y="11.53" pressure="0.82"/>
    <point x="24.57" y="17.29" pressure="0.9"/>
    <point x="30.15" y="23.15" pressure="0.95"/>
    <point x="37.28" y="26.98" pressure="0.99"/>
    <point x="45.16" y="28.82" pressure="1.0"/>
    <point x="53.24" y="29.16" pressure="0.99"/>
    <point x="61.31" y="28.63" pressure="0.95"/>
    <point x="69.28" y="27.25" pressure="0.9"/>
    <point x="77.36" y="26.82" pressure="0.82"/>
    <point x="85.18" y="24.76" pressure="0.74"/>
  </stroke>
  <stroke id="72" atlas="0" sx="1339" sy="0" w="50" h="94" x="62" y="118" layer="0" colour="#5E0C04" size="16.18">
    <point x="101.5" y="201.5" pressure="0.74"/>
    <point x="97.24" y="194.62" pressure="0.82"/>
    <point x="92.59" y="188.0" pressure="0.9"/>
    <point x="87.85" y="181.44" pressure="0.95"/>
    <point x="83.42" y="174.68" pressure="0.99"/>
    <point x="79.53" y="167.58" pressure="1.0"/>
    <point x="76.34" y="160.15" pressure="0.99"/>
    <point x="74.09" y="152.38" pressure="0.95"/>
    <point x="73.14" y="144.34" pressure="0.9"/>
    <point x="74.04" y="136.3" pressure="0.82"/>
    <point x="76.78" y="128.69" pressure="0.74"/>
  </stroke>
  <stroke id="73" atlas="0" sx="1884" sy="227" w="95" h="51" x="72" y="189" layer="0" colour="#260601" size="16.18">
    <point x="156.5" y="199.5" pressure="0.74"/>
    <point x="150.94" y="205.38" pressure="0.82"/>
    <point x="144.27" y="209.96" pressure="0.9"/>
    <point x="136.95" y="213.39" pressure="0.95"/>
    <point x="129.32" y="216.07" pressure="0.99"/>
    <point x="121.57" y="218.42" pressure="1.0"/>
    <point x="113.82" y="220.72" pressure="0.99"/>
    <point x="105.95" y="222.6" pressure="0.95"/>
    <point x="98.68" y="226.16" pressure="0.9"/>
    <point x="90.91" y="228.39" pressure="0.82"/>
    <point x="82.88" y="229.37" pressure="0.74"/>
  </stroke>
  <stroke id="74" atlas="0" sx="304" sy="0" w="41" h="104" x="241" y="0" layer="0" colour="#BC6E3C" size="16.18">
    <point x="270.5" y="7.5" pressure="0.74"/>
    <point x="270.43" y="15.59" pressure="0.81"/>
    <point x="269.11" y="23.57" pressure="0.88"/>
    <point x="270.19" y="31.59" pressure="0.94"/>
    <point x="268.69" y="39.54" pressure="0.98"/>
    <point x="267.33" y="47.51" pressure="1.0"/>
    <point x="266.18" y="55.52" pressure="1.0"/>
    <point x="263.83" y="63.26" pressure="0.98"/>
    <point x="262.34" y="71.21" pressure="0.94"/>
    <point x="258.95" y="78.56" pressure="0.88"/>
    <point x="256.6" y="86.3" pressure="0.81"/>
    <point x="252.01" y="92.96" pressure="0.74"/>
  </stroke>
  <stroke id="75" atlas="0" sx="1097" sy="227" w="73" h="59" x="0" y="0" layer="0" colour="#622E16" size="16.18">
    <point x="62.5" y="6.5" pressure="0.75"/>
    <point x="55.76" y="10.98" pressure="0.84"/>
    <point x="49.1" y="15.56" pressure="0.91"/>
    <point x="42.43" y="20.14" pressure="0.97"/>
    <point x="35.84" y="24.84" pressure="1.0"/>
    <point x="29.32" y="29.63" pressure="1.0"/>
    <point x="22.8" y="34.42" pressure="0.97"/>
    <point x="16.24" y="39.15" pressure="0.91"/>
    <point x="9.67" y="43.87" pressure="0.84"/>
    <point x="3.01" y="48.47" pressure="0.75"/>
  </stroke>
  <stroke id="76" atlas="0" sx="862" sy="139" w="66" h="80" x="6" y="160" layer="0" colour="#C9936B" size="16.18">
    <point x="61.5" y="237.5" pressure="0.74"/>
    <point x="57.26" y="230.61" pressure="0.82"/>
    <point x="52.6" y="224.0" pressure="0.9"/>
    <point x="47.71" y="217.55" pressure="0.95"/>
    <point x="42.73" y="211.17" pressure="0.99"/>
    <point x="37.86" y="204.72" pressure="1.0"/>
    <point x="33.16" y="198.13" pressure="0.99"/>
    <point x="28.77" y="191.34" pressure="0.95"/>
    <point x="24.39" y="184.54" pressure="0.9"/>
    <point x="20.27" y="177.57" pressure="0.82"/>
    <point x="16.66" y="170.33" pressure="0.74"/>
  </stroke>
  <stroke id="77" atlas="0" sx="0" sy="346" w="99" h="41" x="100" y="197" layer="0" colour="#4F0C04" size="16.18">
    <point x="188.5" y="207.5" pressure="0.74"/>
    <point x="180.78" y="209.93" pressure="0.82"/>
    <point x="173.02" y="212.21" pressure="0.9"/>
    <point x="165.36" y="214.8" pressure="0.95"/>
    <point x="157.71" y="217.44" pressure="0.99"/>
    <point x="149.93" y="219.67" pressure="1.0"/>
    <point x="142.01" y="221.31" pressure="0.99"/>
    <point x="134.0" y="222.45" pressure="0.95"/>
    <point x="125.95" y="223.26" pressure="0.9"/>
    <point x="117.95" y="224.44" pressure="0.82"/>
    <point x="110.39" y="227.32" pressure="0.74"/>
  </stroke>
  <stroke id="78" atlas="0" sx="194" sy="346" w="93" h="41" x="136" y="68" layer="0" colour="#E18D34" size="16.18">
    <point x="146.5" y="98.5" pressure="0.74"/>
    <point x="152.02" y="92.59" pressure="0.82"/>
    <point x="158.7" y="88.03" pressure="0.9"/>
    <point x="165.96" y="84.45" pressure="0.95"/>
    <point x="173.64" y="81.9" pressure="0.99"/>
    <point x="181.56" y="80.28" pressure="1.0"/>
    <point x="189.65" y="80.04" pressure="0.99"/>
    <point x="197.71" y="79.36" pressure="0.95"/>
    <point x="205.63" y="81.0" pressure="0.9"/>
    <point x="212.79" y="84.76" pressure="0.82"/>
    <point x="218.61" y="90.39" pressure="0.74"/>
  </stroke>
  <stroke id="79" atlas="0" sx="1470" sy="346" w="26" h="35" x="61" y="0" layer="0" colour="#BC5B28" size="16.18">
    <point x="72.5" y="24.5" pressure="0.81"/>
    <point x="72.31" y="16.41" pressure="0.98"/>
    <point x="73.61" y="8.43" pressure="0.98"/>
    <point x="76.35" y="0.82" pressure="0.81"/>
  </stroke>
  <stroke id="80" atlas="0" sx="906" sy="227" w="56" h="61" x="264" y="0" layer="0" colour="#B5653A" size="16.18">
    <point x="274.5" y="50.5" pressure="0.75"/>
    <point x="282.57" y="49.94" pressure="0.84"/>
    <point x="290.22" y="47.32" pressure="0.91"/>
    <point x="297.6" y="44.0" pressure="0.97"/>
    <point x="303.98" y="39.03" pressure="1.0"/>
    <point x="308.53" y="32.34" pressure="1.0"/>
    <point x="311.25" y="24.72" pressure="0.97"/>
    <point x="312.98" y="16.81" pressure="0.91"/>
    <point x="314.63" y="8.9" pressure="0.84"/>
    <point x="315.62" y="0.87" pressure="0.75"/>
  </stroke>
  <stroke id="81" atlas="0" sx="202" sy="139" w="58" h="86" x="171" y="50" layer="0" colour="#BE7C47" size="16.18">
    <point x="181.5" y="60.5" pressure="0.74"/>
    <point x="188.36" y="64.79" pressure="0.82"/>
    <point x="195.07" y="69.3" pressure="0.9"/>
    <point x="201.48" y="74.25" pressure="0.95"/>
    <point x="207.42" y="79.73" pressure="0.99"/>
    <point x="212.26" y="86.22" pressure="1.0"/>
    <point x="215.67" y="93.55" pressure="0.99"/>
    <point x="217.34" y="101.47" pressure="0.95"/>
    <point x="217.41" y="109.56" pressure="0.9"/>
    <point x="215.84" y="117.49" pressure="0.82"/>
    <point x="216.16" y="125.58" pressure="0.74"/>
  </stroke>
  <stroke id="82" atlas="0" sx="1178" sy="0" w="53" h="94" x="77" y="122" layer="0" colour="#090100" size="16.18">
    <point x="119.5" y="205.5" pressure="0.74"/>
    <point x="115.19" y="198.65" pressure="0.82"/>
    <point x="111.51" y="191.45" pressure="0.9"/>
    <point x="109.27" y="183.68" pressure="0.95"/>
    <point x="104.78" y="176.94" pressure="0.99"/>
    <point x="99.77" y="170.59" pressure="1.0"/>
    <point x="95.37" y="163.81" pressure="0.99"/>
    <point x="92.14" y="156.38" pressure="0.95"/>
    <point x="89.59" y="148.71" pressure="0.9"/>
    <point x="88.25" y="140.73" pressure="0.82"/>
    <point x="88.43" y="132.64" pressure="0.74"/>
  </stroke>
  <stroke id="83" atlas="0" sx="1745" sy="0" w="64" h="88" x="18" y="130" layer="0" colour="#944128" size="16.18">
    <point x="28.5" y="140.5" pressure="0.74"/>
    <point x="34.85" y="145.51" pressure="0.82"/>
    <point x="40.62" y="151.19" pressure="0.9"/>
    <point x="45.63" y="157.54" pressure="0.95"/>
    <point x="49.43" y="164.68" pressure="0.99"/>
    <point x="51.8" y="172.41" pressure="1.0"/>
    <point x="54.18" y="180.14" pressure="0.99"/>
    <point x="57.61" y="187.47" pressure="0.95"/>
    <point x="62.34" y="194.03" pressure="0.9"/>
    <point x="66.42" y="201.02" pressure="0.82"/>
    <point x="71.11" y="207.62" pressure="0.74"/>
  </stroke>
  <stroke id="84" atlas="0" sx="772" sy="227" w="133" h="61" x="187" y="179" layer="0" colour="#B85B2B" size="16.18">
    <point x="313.5" y="200.5" pressure="0.73"/>
    <point x="306.2" y="197.02" pressure="0.78"/>
    <point x="299.01" y="193.3" pressure="0.83"/>
    <point x="291.06" y="191.8" pressure="0.88"/>
    <point x="283.03" y="190.83" pressure="0.92"/>
    <point x="274.95" y="191.3" pressure="0.96"/>
    <point x="266.9" y="190.54" pressure="0.98"/>
    <point x="259.01" y="192.32" pressure="0.99"/>
    <point x="251.83" y="196.06" pressure="1.0"/>
    <point x="246.11" y="201.77" pressure="0.99"/>
    <point x="238.97" y="205.58" pressure="0.98"/>
    <point x="232.03" y="209.73" pressure="0.96"/>
    <point x="225.2" y="214.08" pressure="0.92"/>
    <point x="218.35" y="218.39" pressure="0.88"/>
    <point x="211.43" y="222.57" pressure="0.83"/>
    <point x="204.41" y="226.6" pressure="0.78"/>
    <point x="197.28" y="230.41" pressure="0.73"/>
  </stroke>
  <stroke id="85" atlas="0" sx="1004" sy="227" w="92" h="59" x="184" y="173" layer="0" colour="#9F2F14" size="16.18">
    <point x="194.5" y="221.5" pressure="0.74"/>
    <point x="202.01" y="218.49" pressure="0.82"/>
    <point x="209.47" y="215.35" pressure="0.9"/>
    <point x="216.87" y="212.09" pressure="0.95"/>
    <point x="224.29" y="208.86" pressure="0.99"/>
    <point x="231.59" y="205.38" pressure="1.0"/>
    <point x="238.69" y="201.5" pressure="0.99"/>
    <point x="245.53" y="197.18" pressure="0.95"/>
    <point x="252.29" y="192.74" pressure="0.9"/>
    <point x="259.45" y="188.98" pressure="0.82"/>
    <point x="265.52" y="183.63" pressure="0.74"/>
  </stroke>
  <stroke id="86" atlas="0" sx="341" sy="227" w="47" h="66" x="244" y="0" layer="0" colour="#D77942" size="16.18">
    <point x="254.5" y="55.5" pressure="0.76"/>
    <point x="258.04" y="48.22" pressure="0.87"/>
    <point x="261.52" y="40.92" pressure="0.95"/>
    <point x="263.85" y="33.17" pressure="0.99"/>
    <point x="266.91" y="25.69" pressure="0.99"/>
    <point x="272.03" y="19.42" pressure="0.95"/>
    <point x="276.46" y="12.65" pressure="0.87"/>
    <point x="280.63" y="5.72" pressure="0.76"/>
  </stroke>
  <stroke id="87" atlas="0" sx="982" sy="294" w="43" h="45" x="277" y="110" layer="0" colour="#7F4123" size="16.18">
    <point x="287.5" y="144.5" pressure="0.78"/>
    <point x="292.67" y="138.28" pressure="0.91"/>
    <point x="298.53" y="132.7" pressure="0.99"/>
    <point x="304.74" y="127.51" pressure="0.99"/>
    <point x="311.56" y="123.17" pressure="0.91"/>
    <point x="319.11" y="120.27" pressure="0.78"/>
  </stroke>
  <stroke id="88" atlas="0" sx="632" sy="227" w="90" h="63" x="2" y="24" layer="0" colour="#AD4F22" size="16.18">
    <point x="12.5" y="76.5" pressure="0.74"/>
    <point x="19.16" y="71.91" pressure="0.82"/>
    <point x="25.96" y="67.52" pressure="0.9"/>
    <point x="33.0" y="63.54" pressure="0.95"/>
    <point x="39.92" y="59.35" pressure="0.99"/>
    <point x="46.64" y="54.84" pressure="1.0"/>
    <point x="53.66" y="50.82" pressure="0.99"/>
    <point x="60.74" y="46.91" pressure="0.95"/>
    <point x="67.34" y="42.24" pressure="0.9"/>
    <point x="74.09" y="37.78" pressure="0.82"/>
    <point x="81.32" y="34.13" pressure="0.74"/>
  </stroke>
  <stroke id="89" atlas="0" sx="1810" sy="0" w="63" h="88" x="30" y="120" layer="0" colour="#781607" size="16.18">
    <point x="82.5" y="197.5" pressure="0.74"/>
    <point x="76.46" y="192.12" pressure="0.82"/>
    <point x="70.53" y="186.61" pressure="0.9"/>
    <point x="64.78" y="180.92" pressure="0.95"/>
    <point x="59.26" y="175.01" pressure="0.99"/>
    <point x="54.0" y="168.87" pressure="1.0"/>
    <point x="49.84" y="161.92" pressure="0.99"/>
    <point x="47.27" y="154.25" pressure="0.95"/>
    <point x="44.84" y="146.54" pressure="0.9"/>
    <point x="42.36" y="138.84" pressure="0.82"/>
    <point x="40.14" y="131.06" pressure="0.74"/>
  </stroke>
  <stroke id="90" atlas="0" sx="472" sy="227" w="73" h="65" x="247" y="63" layer="0" colour="#E7965C" size="16.18">
    <point x="310.5" y="73.5" pressure="0.74"/>
    <point x="310.24" y="81.59" pressure="0.82"/>
    <point x="309.48" y="89.64" pressure="0.9"/>
    <point x="307.24" y="97.41" pressure="0.95"/>
    <point x="302.94" y="104.27" pressure="0.99"/>
    <point x="296.74" y="109.46" pressure="1.0"/>
    <point x="289.23" y="112.48" pressure="0.99"/>
    <point x="281.23" y="113.69" pressure="0.95"/>
    <point x="273.29" y="115.22" pressure="0.9"/>
    <point x="265.38" y="116.91" pressure="0.82"/>
    <point x="257.29" y="116.93" pressure="0.74"/>
  </stroke>
  <stroke id="91" atlas="0" sx="1823" sy="294" w="57" h="42" x="263" y="23" layer="0" colour="#A15C34" size="16.18">
    <point x="273.5" y="33.5" pressure="0.77"/>
    <point x="281.27" y="35.77" pressure="0.89"/>
    <point x="288.99" y="38.18" pressure="0.97"/>
    <point x="296.65" y="40.78" pressure="1.0"/>
    <point x="303.63" y="44.87" pressure="0.97"/>
    <point x="309.49" y="50.45" pressure="0.89"/>
    <point x="316.8" y="53.91" pressure="0.77"/>
  </stroke>
  <stroke id="92" atlas="0" sx="615" sy="0" w="36" h="100" x="216" y="100" layer="0" colour="#C83212" size="16.18">
    <point x="241.5" y="110.5" pressure="0.74"/>
    <point x="239.87" y="118.42" pressure="0.82"/>
    <point x="238.79" y="126.44" pressure="0.9"/>
    <point x="236.15" y="134.09" pressure="0.95"/>
    <point x="233.95" y="141.87" pressure="0.99"/>
    <point x="232.88" y="149.89" pressure="1.0"/>
    <point x="232.12" y="157.95" pressure="0.99"/>
    <point x="230.63" y="165.9" pressure="0.95"/>
    <point x="228.68" y="173.75" pressure="0.9"/>
    <point x="227.9" y="181.8" pressure="0.82"/>
    <point x="226.88" y="189.83" pressure="0.74"/>
  </stroke>
  <stroke id="93" atlas="0" sx="723" sy="227" w="48" h="62" x="272" y="84" layer="0" colour="#CB7D48" size="16.18">
    <point x="282.5" y="94.5" pressure="0.76"/>
    <point x="284.11" y="102.43" pressure="0.87"/>
    <point x="287.95" y="109.55" pressure="0.95"/>
    <point x="293.35" y="115.57" pressure="0.99"/>
    <point x="298.26" y="122.0" pressure="0.99"/>
    <point x="304.29" y="127.4" pressure="0.95"/>
    <point x="311.32" y="131.39" pressure="0.87"/>
    <point x="318.22" y="135.61" pressure="0.76"/>
  </stroke>
  <stroke id="94" atlas="0" sx="924" sy="388" w="35" h="28" x="285" y="113" layer="0" colour="#8B4F2D" size="16.18">
    <point x="295.5" y="123.5" pressure="0.81"/>
    <point x="303.13" y="126.19" pressure="0.98"/>
    <point x="311.06" y="127.78" pressure="0.98"/>
    <point x="318.84" y="130.02" pressure="0.81"/>
  </stroke>
  <stroke id="95" atlas="0" sx="696" sy="294" w="145" h="45" x="54" y="111" layer="0" colour="#73412E" size="16.18">
    <point x="188.5" y="145.5" pressure="0.73"/>
    <point x="180.88" y="142.78" pressure="0.78"/>
    <point x="173.02" y="140.86" pressure="0.83"/>
    <point x="164.94" y="141.28" pressure="0.88"/>
    <point x="156.94" y="140.13" pressure="0.92"/>
    <point x="148.99" y="138.6" pressure="0.96"/>
    <point x="141.27" y="136.18" pressure="0.98"/>
    <point x="134.29" y="132.1" pressure="0.99"/>
    <point x="126.83" y="128.96" pressure="1.0"/>
    <point x="119.22" y="126.22" pressure="0.99"/>
    <point x="111.15" y="125.74" pressure="0.98"/>
    <point x="103.44" y="123.26" pressure="0.96"/>
    <point x="95.37" y="122.82" pressure="0.92"/>
    <point x="87.54" y="124.87" pressure="0.88"/>
    <point x="79.92" y="127.6" pressure="0.83"/>
    <point x="72.36" y="130.47" pressure="0.78"/>
    <point x="64.92" y="133.64" pressure="0.73"/>
  </stroke>
  <stroke id="96" atlas="0" sx="502" sy="139" w="53" h="85" x="232" y="0" layer="0" colour="#C8723A" size="16.18">
    <point x="242.5" y="3.5" pressure="0.74"/>
    <point x="247.25" y="10.05" pressure="0.82"/>
    <point x="253.46" y="15.23" pressure="0.9"/>
    <point x="258.22" y="21.77" pressure="0.95"/>
    <point x="261.65" y="29.1" pressure="0.99"/>
    <point x="266.82" y="35.32" pressure="1.0"/>
    <point x="270.07" y="42.73" pressure="0.99"/>
    <point x="272.87" y="50.32" pressure="0.95"/>
    <point x="273.55" y="58.38" pressure="0.9"/>
    <point x="273.87" y="66.47" pressure="0.82"/>
    <point x="272.49" y="74.44" pressure="0.74"/>
  </stroke>
  <stroke id="97" atlas="0" sx="354" sy="346" w="92" h="40" x="214" y="16" layer="0" colour="#C48155" size="16.18">
    <point x="295.5" y="26.5" pressure="0.74"/>
    <point x="291.2" y="33.35" pressure="0.82"/>
    <point x="284.99" y="38.54" pressure="0.9"/>
    <point x="277.8" y="42.24" pressure="0.95"/>
    <point x="269.91" y="44.03" pressure="0.99"/>
    <point x="261.86" y="43.25" pressure="1.0"/>
    <point x="254.28" y="40.4" pressure="0.99"/>
    <point x="247.4" y="36.15" pressure="0.95"/>
    <point x="239.65" y="33.83" pressure="0.9"/>
    <point x="231.82" y="31.79" pressure="0.82"/>
    <point x="224.73" y="27.9" pressure="0.74"/>
  </stroke>
  <stroke id="98" atlas="0" sx="389" sy="227" w="82" h="65" x="20" y="175" layer="0" colour="#000000" size="16.18">
    <point x="91.5" y="237.5" pressure="0.74"/>
    <point x="85.26" y="232.35" pressure="0.82"/>
    <point x="78.98" y="227.26" pressure="0.9"/>
    <point x="72.4" y="222.55" pressure="0.95"/>
    <point x="66.24" y="217.3" pressure="0.99"/>
    <point x="59.1" y="213.5" pressure="1.0"/>
    <point x="52.44" y="208.9" pressure="0.99"/>
    <point x="46.17" y="203.79" pressure="0.95"/>
    <point x="40.35" y="198.17" pressure="0.9"/>
    <point x="35.01" y="192.09" pressure="0.82"/>
    <point x="30.1" y="185.66" pressure="0.74"/>
  </stroke>
  <stroke id="99" atlas="0" sx="117" sy="294" w="70" h="50" x="221" y="190" layer="0" colour="#AC5A2E" size="16.18">
    <point x="280.5" y="200.5" pressure="0.75"/>
    <point x="272.44" y="201.17" pressure="0.85"/>
    <point x="264.66" y="203.38" pressure="0.93"/>
    <point x="257.81" y="207.7" pressure="0.98"/>
    <point x="251.81" y="213.12" pressure="1.0"/>
    <point x="246.37" y="219.11" pressure="0.98"/>
    <point x="241.13" y="225.27" pressure="0.93"/>
    <point x="236.23" y="231.71" pressure="0.85"/>
    <point x="231.22" y="238.06" pressure="0.75"/>
  </stroke>
  <stroke id="100" atlas="0" sx="103" sy="0" w="105" h="110" x="153" y="33" layer="0" colour="#DC7A3D" size="16.18">
    <point x="247.5" y="43.5" pressure="0.73"/>
    <point x="243.16" y="50.33" pressure="0.78"/>
    <point x="240.34" y="57.91" pressure="0.83"/>
    <point x="236.18" y="64.85" pressure="0.88"/>
    <point x="232.77" y="72.19" pressure="0.92"/>
    <point x="227.66" y="78.46" pressure="0.96"/>
    <point x="222.94" y="85.03" pressure="0.98"/>
    <point x="218.64" y="91.88" pressure="0.99"/>
    <point x="214.48" y="98.82" pressure="1.0"/>
    <point x="210.18" y="105.67" pressure="0.99"/>
    <point x="205.45" y="112.24" pressure="0.98"/>
    <point x="200.15" y="118.35" pressure="0.96"/>
    <point x="194.02" y="123.63" pressure="0.92"/>
    <point x="186.55" y="126.74" pressure="0.88"/>
    <point x="178.78" y="128.99" pressure="0.83"/>
    <point x="170.95" y="130.99" pressure="0.78"/>
    <point x="163.05" y="132.75" pressure="0.73"/>
  </stroke>
  <stroke id="101" atlas="0" sx="936" sy="294" w="45" h="45" x="0" y="23" layer="0" colour="#BB501F" size="16.18">
    <point x="34.5" y="33.5" pressure="0.78"/>
    <point x="28.14" y="38.5" pressure="0.91"/>
    <point x="21.73" y="43.44" pressure="0.99"/>
    <point x="15.23" y="48.25" pressure="0.99"/>
    <point x="8.73" y="53.06" pressure="0.91"/>
    <point x="2.1" y="57.71" pressure="0.78"/>
  </stroke>
  <stroke id="102" atlas="0" sx="929" sy="139" w="70" h="77" x="17" y="39" layer="0" colour="#AC512A" size="16.18">
    <point x="27.5" y="105.5" pressure="0.74"/>
    <point x="28.82" y="97.52" pressure="0.82"/>
    <point x="30.53" y="89.61" pressure="0.9"/>
    <point x="32.43" y="81.75" pressure="0.95"/>
    <point x="36.43" y="74.72" pressure="0.99"/>
    <point x="41.42" y="68.35" pressure="1.0"/>
    <point x="47.21" y="62.7" pressure="0.99"/>
    <point x="53.94" y="58.2" pressure="0.95"/>
    <point x="61.56" y="55.5" pressure="0.9"/>
    <point x="69.29" y="53.11" pressure="0.82"/>
    <point x="76.36" y="49.17" pressure="0.74"/>
  </stroke>
  <stroke id="103" atlas="0" sx="209" sy="0" w="48" h="107" x="141" y="133" layer="0" colour="#5A2315" size="16.18">
    <point x="173.5" y="143.5" pressure="0.73"/>
    <point x="173.26" y="151.59" pressure="0.8"/>
    <point x="174.03" y="159.64" pressure="0.86"/>
    <point x="174.54" y="167.71" pressure="0.91"/>
    <point x="174.46" y="175.8" pressure="0.95"/>
    <point x="174.67" y="183.89" pressure="0.98"/>
    <point x="175.6" y="191.93" pressure="1.0"/>
    <point x="177.51" y="199.79" pressure="1.0"/>
    <point x="177.25" y="207.87" pressure="0.98"/>
    <point x="174.71" y="215.55" pressure="0.95"/>
    <point x="170.66" y="222.56" pressure="0.91"/>
    <point x="165.36" y="228.67" pressure="0.86"/>
    <point x="158.93" y="233.57" pressure="0.8"/>
    <point x="151.87" y="237.52" pressure="0.73"/>
  </stroke>
  <stroke id="104" atlas="0" sx="21" sy="294" w="95" h="50" x="64" y="76" layer="0" colour="#C33212" size="16.18">
    <point x="74.5" y="89.5" pressure="0.74"/>
    <point x="82.22" y="87.09" pressure="0.82"/>
    <point x="90.31" y="86.92" pressure="0.9"/>
    <point x="98.18" y="88.79" pressure="0.95"/>
    <point x="105.36" y="92.52" pressure="0.99"/>
    <point x="112.29" y="96.69" pressure="1.0"/>
    <point x="119.27" y="100.78" pressure="0.99"/>
    <point x="126.28" y="104.83" pressure="0.95"/>
    <point x="133.36" y="108.75" pressure="0.9"/>
    <point x="140.58" y="112.38" pressure="0.82"/>
    <point x="147.97" y="115.69" pressure="0.74"/>
  </stroke>
  <stroke id="105" atlas="0" sx="918" sy="0" w="45" h="96" x="275" y="140" layer="0" colour="#9E4F27" size="16.18">
    <point x="312.5" y="150.5" pressure="0.74"/>
    <point x="309.23" y="157.9" pressure="0.82"/>
    <point x="307.24" y="165.74" pressure="0.9"/>
    <point x="303.64" y="172.99" pressure="0.95"/>
    <point x="299.6" y="179.99" pressure="0.99"/>
    <point x="297.09" y="187.69" pressure="1.0"/>
    <point x="296.86" y="195.77" pressure="0.99"/>
    <point x="294.39" y="203.47" pressure="0.95"/>
    <point x="290.5" y="210.57" pressure="0.9"/>
    <point x="288.97" y="218.52" pressure="0.82"/>
    <point x="285.54" y="225.84" pressure="0.74"/>
  </stroke>
  <stroke id="106" atlas="0" sx="556" sy="139" w="69" h="83" x="54" y="70" layer="0" colour="#AA2A0F" size="16.18">
    <point x="64.5" y="80.5" pressure="0.74"/>
    <point x="71.09" y="85.2" pressure="0.82"/>
    <point x="77.48" y="90.15" pressure="0.9"/>
    <point x="82.15" y="96.76" pressure="0.95"/>
    <point x="85.38" y="104.18" pressure="0.99"/>
    <point x="88.36" y="111.7" pressure="1.0"/>
    <point x="91.55" y="119.13" pressure="0.99"/>
    <point x="94.79" y="126.54" pressure="0.95"/>
    <point x="100.09" y="132.66" pressure="0.9"/>
    <point x="106.17" y="137.99" pressure="0.82"/>
    <point x="112.73" y="142.73" pressure="0.74"/>
  </stroke>
  <stroke id="107" atlas="0" sx="1087" sy="0" w="34" h="96" x="0" y="144" layer="0" colour="#E1BA93" size="16.18">
    <point x="21.5" y="230.5" pressure="0.74"/>
    <point x="22.79" y="222.51" pressure="0.82"/>
    <point x="21.66" y="214.5" pressure="0.9"/>
    <point x="18.06" y="207.26" pressure="0.95"/>
    <point x="13.23" y="200.76" pressure="0.99"/>
    <point x="10.68" y="193.09" pressure="1.0"/>
    <point x="9.12" y="185.15" pressure="0.99"/>
    <point x="8.8" y="177.07" pressure="0.95"/>
    <point x="10.66" y="169.19" pressure="0.9"/>
    <point x="14.47" y="162.06" pressure="0.82"/>
    <point x="17.27" y="154.47" pressure="0.74"/>
  </stroke>
  <stroke id="108" atlas="0" sx="564" sy="294" w="97" h="46" x="111" y="194" layer="0" colour="#651306" size="16.18">
    <point x="197.5" y="204.5" pressure="0.74"/>
    <point x="190.65" y="208.8" pressure="0.82"/>
    <point x="183.59" y="212.76" pressure="0.9"/>
    <point x="176.34" y="216.35" pressure="0.95"/>
    <point x="168.99" y="219.73" pressure="0.99"/>
    <point x="161.53" y="222.86" pressure="1.0"/>
    <point x="153.92" y="225.6" pressure="0.99"/>
    <point x="146.12" y="227.74" pressure="0.95"/>
    <point x="138.17" y="229.25" pressure="0.9"/>
    <point x="130.13" y="230.14" pressure="0.82"/>
    <point x="122.05" y="230.47" pressure="0.74"/>
  </stroke>
  <stroke id="109" atlas="0" sx="964" sy="0" w="41" h="96" x="80" y="131" layer="0" colour="#4C130A" size="16.18">
    <point x="108.5" y="141.5" pressure="0.74"/>
    <point x="109.62" y="149.51" pressure="0.82"/>
    <point x="109.21" y="157.59" pressure="0.9"/>
    <point x="109.53" y="165.67" pressure="0.95"/>
    <point x="108.3" y="173.67" pressure="0.99"/>
    <point x="104.7" y="180.92" pressure="1.0"/>
    <point x="99.01" y="186.66" pressure="0.99"/>
    <point x="94.18" y="193.16" pressure="0.95"/>
    <point x="91.51" y="200.79" pressure="0.9"/>
    <point x="90.91" y="208.86" pressure="0.82"/>
    <point x="92.28" y="216.83" pressure="0.74"/>
  </stroke>
  <stroke id="110" atlas="0" sx="1675" sy="227" w="63" h="53" x="0" y="14" layer="0" colour="#A1481C" size="16.18">
    <point x="52.5" y="24.5" pressure="0.76"/>
    <point x="45.78" y="29.0" pressure="0.87"/>
    <point x="38.99" y="33.4" pressure="0.95"/>
    <point x="32.35" y="38.03" pressure="0.99"/>
    <point x="25.8" y="42.77" pressure="0.99"/>
    <point x="19.17" y="47.41" pressure="0.95"/>
    <point x="12.66" y="52.2" pressure="0.87"/>
    <point x="5.96" y="56.75" pressure="0.76"/>
  </stroke>
  <stroke id="111" atlas="0" sx="1534" sy="294" w="63" h="43" x="257" y="134" layer="0" colour="#BB5226" size="16.18">
    <point x="267.5" y="144.5" pressure="0.76"/>
    <point x="272.49" y="150.87" pressure="0.87"/>
    <point x="278.18" y="156.62" pressure="0.95"/>
    <point x="284.56" y="161.6" pressure="0.99"/>
    <point x="292.17" y="164.34" pressure="0.99"/>
    <point x="300.15" y="165.66" pressure="0.95"/>
    <point x="308.24" y="165.53" pressure="0.87"/>
    <point x="316.25" y="164.44" pressure="0.76"/>
  </stroke>
  <stroke id="112" atlas="0" sx="1442" sy="346" w="27" h="35" x="0" y="36" layer="0" colour="#BC5B26" size="16.18">
    <point x="15.5" y="59.5" pressure="0.85"/>
    <point x="11.19" y="52.65" pressure="1.0"/>
    <point x="4.97" y="47.48" pressure="0.85"/>
  </stroke>
  <stroke id="113" atlas="0" sx="1598" sy="294" w="98" h="42" x="111" y="173" layer="0" colour="#3F100B" size="16.18">
    <point x="121.5" y="183.5" pressure="0.74"/>
    <point x="128.21" y="188.02" pressure="0.82"/>
    <point x="135.67" y="191.14" pressure="0.9"/>
    <point x="143.53" y="193.06" pressure="0.95"/>
    <point x="151.53" y="194.27" pressure="0.99"/>
    <point x="159.58" y="195.04" pressure="1.0"/>
    <point x="167.67" y="195.26" pressure="0.99"/>
    <point x="175.52" y="197.21" pressure="0.95"/>
    <point x="182.41" y="201.45" pressure="0.9"/>
    <point x="190.19" y="203.69" pressure="0.82"/>
    <point x="198.25" y="204.38" pressure="0.74"/>
  </stroke>
  <stroke id="114" atlas="0" sx="546" sy="227" w="85" h="64" x="168" y="65" layer="0" colour="#E3BDA4" size="16.18">
    <point x="178.5" y="118.5" pressure="0.74"/>
    <point x="186.32" y="116.42" pressure="0.82"/>
    <point x="194.08" y="114.14" pressure="0.9"/>
    <point x="201.74" y="111.52" pressure="0.95"/>
    <point x="209.22" y="108.45" pressure="0.99"/>
    <point x="216.45" y="104.83" pressure="1.0"/>
    <point x="223.27" y="100.47" pressure="0.99"/>
    <point x="230.13" y="96.19" pressure="0.95"/>
    <point x="235.92" y="90.54" pressure="0.9"/>
    <point x="240.25" y="83.7" pressure="0.82"/>
    <point x="242.58" y="75.96" pressure="0.74"/>
  </stroke>
  <stroke id="115" atlas="0" sx="1441" sy="139" w="78" h="72" x="177" y="53" layer="0" colour="#CAAB90" size="16.18">
    <point x="187.5" y="114.5" pressure="0.74"/>
    <point x="195.03" y="111.55" pressure="0.82"/>
    <point x="202.47" y="108.37" pressure="0.9"/>
    <point x="209.73" y="104.8" pressure="0.95"/>
    <point x="216.71" y="100.71" pressure="0.99"/>
    <point x="223.22" y="95.91" pressure="1.0"/>
    <point x="229.3" y="90.57" pressure="0.99"/>
    <point x="235.88" y="85.86" pressure="0.95"/>
    <point x="240.76" y="79.41" pressure="0.9"/>
    <point x="243.57" y="71.82" pressure="0.82"/>
    <point x="244.27" y="63.76" pressure="0.74"/>
  </stroke>
  <stroke id="116" atlas="0" sx="1828" sy="388" w="18" h="23" x="0" y="167" layer="0" colour="#D58D5B" size="16.18">
    <point x="6.5" y="178.5" pressure="1.0"/>
  </stroke>
  <stroke id="117" atlas="0" sx="1006" sy="0" w="40" h="96" x="186" y="58" layer="0" colour="#E5A268" size="16.18">
    <point x="196.5" y="68.5" pressure="0.74"/>
    <point x="201.87" y="74.55" pressure="0.82"/>
    <point x="207.0" y="80.81" pressure="0.9"/>
    <point x="211.09" y="87.78" pressure="0.95"/>
    <point x="213.75" y="95.42" pressure="0.99"/>
    <point x="214.7" y="103.46" pressure="1.0"/>
    <point x="214.06" y="111.52" pressure="0.99"/>
    <point x="212.33" y="119.43" pressure="0.95"/>
    <point x="212.56" y="127.51" pressure="0.9"/>
    <point x="211.39" y="135.52" pressure="0.82"/>
    <point x="212.26" y="143.56" pressure="0.74"/>
  </stroke>
  <stroke id="118" atlas="0" sx="1896" sy="388" w="14" h="23" x="306" y="180" layer="0" colour="#9E4B21" size="16.18">
    <point x="317.5" y="191.5" pressure="1.0"/>
  </stroke>
  <stroke id="119" atlas="0" sx="1431" sy="0" w="45" h="93" x="18" y="39" layer="0" colour="#A12B11" size="16.18">
    <point x="39.5" y="121.5" pressure="0.74"/>
    <point x="35.7" y="114.36" pressure="0.82"/>
    <point x="32.82" y="106.8" pressure="0.9"/>
    <point x="30.94" y="98.93" pressure="0.95"/>
    <point x="30.19" y="90.87" pressure="0.99"/>
    <point x="30.27" y="82.78" pressure="1.0"/>
    <point x="32.57" y="75.03" pressure="0.99"/>
    <point x="36.25" y="67.83" pressure="0.95"/>
    <point x="41.41" y="61.6" pressure="0.9"/>
    <point x="46.59" y="55.38" pressure="0.82"/>
    <point x="52.61" y="49.97" pressure="0.74"/>
  </stroke>
  <stroke id="120" atlas="0" sx="1876" sy="139" w="62" h="67" x="0" y="0" layer="0" colour="#24180E" size="16.18">
    <point x="51.5" y="0.5" pressure="0.75"/>
    <point x="48.92" y="8.17" pressure="0.84"/>
    <point x="45.27" y="15.39" pressure="0.91"/>
    <point x="40.82" y="22.14" pressure="0.97"/>
    <point x="35.85" y="28.53" pressure="1.0"/>
    <point x="30.5" y="34.6" pressure="1.0"/>
    <point x="24.84" y="40.38" pressure="0.97"/>
    <point x="18.85" y="45.81" pressure="0.91"/>
    <point x="12.73" y="51.11" pressure="0.84"/>
    <point x="6.38" y="56.11" pressure="0.75"/>
  </stroke>
  <stroke id="121" atlas="0" sx="799" sy="346" w="146" h="37" x="49" y="203" layer="0" colour="#8E230D" size="16.18">
    <point x="184.5" y="218.5" pressure="0.73"/>
    <point x="176.75" y="220.84" pressure="0.78"/>
    <point x="169.0" y="223.13" pressure="0.83"/>
    <point x="161.22" y="225.34" pressure="0.88"/>
    <point x="153.41" y="227.48" pressure="0.92"/>
    <point x="145.5" y="229.16" pressure="0.96"/>
    <point x="137.49" y="230.29" pressure="0.98"/>
    <point x="129.42" y="230.9" pressure="0.99"/>
    <point x="121.33" y="230.99" pressure="1.0"/>
    <point x="113.27" y="230.3" pressure="0.99"/>
    <point x="105.29" y="228.97" pressure="0.98"/>
    <point x="97.34" y="227.46" pressure="0.96"/>
    <point x="89.45" y="225.68" pressure="0.92"/>
    <point x="81.63" y="223.63" pressure="0.88"/>
    <point x="73.98" y="221.0" pressure="0.83"/>
    <point x="66.39" y="218.19" pressure="0.78"/>
    <point x="59.81" y="213.48" pressure="0.73"/>
  </stroke>
  <stroke id="122" atlas="0" sx="1980" sy="227" w="51" h="51" x="269" y="101" layer="0" colour="#985631" size="16.18">
    <point x="279.5" y="141.5" pressure="0.77"/>
    <point x="285.05" y="135.62" pressure="0.89"/>
    <point x="290.61" y="129.74" pressure="0.97"/>
    <point x="295.63" y="123.39" pressure="1.0"/>
    <point x="302.19" y="118.66" pressure="0.97"/>
    <point x="309.26" y="114.73" pressure="0.89"/>
    <point x="316.71" y="111.58" pressure="0.77"/>
  </stroke>
  <stroke id="123" atlas="0" sx="0" sy="388" w="99" h="31" x="98" y="0" layer="0" colour="#E9C4AB" size="16.18">
    <point x="186.5" y="20.5" pressure="0.74"/>
    <point x="179.18" y="17.06" pressure="0.82"/>
    <point x="171.77" y="13.81" pressure="0.9"/>
    <point x="164.19" y="10.97" pressure="0.95"/>
    <point x="156.47" y="8.57" pressure="0.99"/>
    <point x="148.6" y="6.69" pressure="1.0"/>
    <point x="140.62" y="5.35" pressure="0.99"/>
    <point x="132.55" y="4.78" pressure="0.95"/>
    <point x="124.48" y="5.33" pressure="0.9"/>
    <point x="116.46" y="6.36" pressure="0.82"/>
    <point x="108.86" y="9.13" pressure="0.74"/>
  </stroke>
  <stroke id="124" atlas="0" sx="842" sy="294" w="93" h="45" x="81" y="64" layer="0" colour="#AD642B" size="16.18">
    <point x="163.5" y="75.5" pressure="0.74"/>
    <point x="155.41" y="75.26" pressure="0.82"/>
    <point x="147.32" y="75.28" pressure="0.9"/>
    <point x="139.24" y="75.49" pressure="0.95"/>
    <point x="131.18" y="76.18" pressure="0.99"/>
    <point x="123.19" y="77.51" pressure="1.0"/>
    <point x="115.31" y="79.29" pressure="0.99"/>
    <point x="107.44" y="81.19" pressure="0.95"/>
    <point x="100.57" y="85.46" pressure="0.9"/>
    <point x="95.24" y="91.55" pressure="0.82"/>
    <point x="91.9" y="98.91" pressure="0.74"/>
  </stroke>
  <stroke id="125" atlas="0" sx="1911" sy="388" w="13" h="23" x="0" y="25" layer="0" colour="#040301" size="16.18">
    <point x="1.5" y="36.5" pressure="1.0"/>
  </stroke>
  <stroke id="126" atlas="0" sx="1675" sy="0" w="35" h="89" x="251" y="151" layer="0" colour="#AE532C" size="16.18">
    <point x="269.5" y="161.5" pressure="0.74"/>
    <point x="271.07" y="169.44" pressure="0.82"/>
    <point x="273.06" y="177.28" pressure="0.9"/>
    <point x="274.16" y="185.29" pressure="0.95"/>
    <point x="274.36" y="193.38" pressure="0.99"/>
    <point x="273.76" y="201.45" pressure="1.0"/>
    <point x="271.76" y="209.29" pressure="0.99"/>
    <point x="269.77" y="217.13" pressure="0.95"/>
    <point x="267.24" y="224.81" pressure="0.9"/>
    <point x="263.53" y="232.0" pressure="0.82"/>
    <point x="261.34" y="239.79" pressure="0.74"/>
  </stroke>
  <stroke id="127" atlas="0" sx="320" sy="139" w="48" h="86" x="240" y="154" layer="0" colour="#7B4423" size="16.18">
    <point x="250.5" y="239.5" pressure="0.74"/>
    <point x="252.45" y="231.65" pressure="0.82"/>
    <point x="255.37" y="224.1" pressure="0.9"/>
    <point x="259.5" y="217.15" pressure="0.95"/>
    <point x="263.83" y="210.31" pressure="0.99"/>
    <point x="267.57" y="203.14" pressure="1.0"/>
    <point x="270.62" y="195.65" pressure="0.99"/>
    <point x="273.5" y="188.09" pressure="0.95"/>
    <point x="274.64" y="180.08" pressure="0.9"/>
    <point x="276.75" y="172.27" pressure="0.82"/>
    <point x="276.77" y="164.18" pressure="0.74"/>
  </stroke>
  <stroke id="128" atlas="0" sx="1171" sy="227" w="94" h="58" x="77" y="124" layer="0" colour="#020000" size="16.18">
    <point x="160.5" y="171.5" pressure="0.74"/>
    <point x="154.76" y="165.8" pressure="0.81"/>
    <point x="151.01" y="158.63" pressure="0.88"/>
    <point x="146.46" y="151.94" pressure="0.94"/>
    <point x="141.12" y="145.86" pressure="0.98"/>
    <point x="134.96" y="140.63" pressure="1.0"/>
    <point x="127.87" y="136.72" pressure="1.0"/>
    <point x="119.95" y="135.1" pressure="0.98"/>
    <point x="111.88" y="135.78" pressure="0.94"/>
    <point x="103.89" y="137.0" pressure="0.88"/>
    <point x="95.8" y="137.17" pressure="0.81"/>
    <point x="87.71" y="137.49" pressure="0.74"/>
  </stroke>
  <stroke id="129" atlas="0" sx="261" sy="139" w="58" h="86" x="24" y="99" layer="0" colour="#AD3114" size="16.18">
    <point x="71.5" y="109.5" pressure="0.74"/>
    <point x="64.4" y="113.38" pressure="0.82"/>
    <point x="57.59" y="117.74" pressure="0.9"/>
    <point x="51.18" y="122.67" pressure="0.95"/>
    <point x="45.13" y="128.05" pressure="0.99"/>
    <point x="40.73" y="134.84" pressure="1.0"/>
    <point x="37.7" y="142.34" pressure="0.99"/>
    <point x="35.7" y="150.18" pressure="0.95"/>
    <point x="34.99" y="158.24" pressure="0.9"/>
    <point x="35.46" y="166.32" pressure="0.82"/>
    <point x="37.2" y="174.22" pressure="0.74"/>
  </stroke>
  <stroke id="130" atlas="0" sx="762" sy="139" w="70" h="82" x="91" y="106" layer="0" colour="#0D0201" size="16.18">
    <point x="150.5" y="177.5" pressure="0.74"/>
    <point x="143.51" y="173.43" pressure="0.82"/>
    <point x="136.3" y="169.77" pressure="0.9"/>
    <point x="129.59" y="165.24" pressure="0.95"/>
    <point x="124.11" y="159.29" pressure="0.99"/>
    <point x="120.51" y="152.05" pressure="1.0"/>
    <point x="117.16" y="144.68" pressure="0.99"/>
    <point x="112.22" y="138.27" pressure="0.95"/>
    <point x="109.26" y="130.75" pressure="0.9"/>
    <point x="104.21" y="124.43" pressure="0.82"/>
    <point x="101.39" y="116.84" pressure="0.74"/>
  </stroke>
  <stroke id="131" atlas="0" sx="241" sy="420" w="12" h="19" x="0" y="221" layer="0" colour="#C29873" size="16.18">
    <point x="0.5" y="232.5" pressure="1.0"/>
  </stroke>
  <stroke id="132" atlas="0" sx="1847" sy="388" w="17" h="23" x="0" y="213" layer="0" colour="#BB8C65" size="16.18">
    <point x="5.5" y="224.5" pressure="1.0"/>
  </stroke>
  <stroke id="133" atlas="0" sx="1680" sy="346" w="36" h="33" x="0" y="199" layer="0" colour="#D3A881" size="16.18">
    <point x="25.5" y="221.5" pressure="0.81"/>
    <point x="18.76" y="217.03" pressure="0.98"/>
    <point x="11.13" y="214.34" pressure="0.98"/>
    <point x="4.52" y="209.68" pressure="0.81"/>
  </stroke>
  <stroke id="134" atlas="0" sx="447" sy="139" w="54" h="85" x="253" y="0" layer="0" colour="#B96A38" size="16.18">
    <point x="263.5" y="2.5" pressure="0.74"/>
    <point x="268.02" y="9.21" pressure="0.82"/>
    <point x="271.43" y="16.55" pressure="0.9"/>
    <point x="272.95" y="24.49" pressure="0.95"/>
    <point x="276.62" y="31.7" pressure="0.99"/>
    <point x="281.32" y="38.29" pressure="1.0"/>
    <point x="287.0" y="44.05" pressure="0.99"/>
    <point x="290.67" y="51.26" pressure="0.95"/>
    <point x="292.4" y="59.16" pressure="0.9"/>
    <point x="294.17" y="67.06" pressure="0.82"/>
    <point x="296.62" y="74.77" pressure="0.74"/>
  </stroke>
  <stroke id="135" atlas="0" sx="1445" sy="294" w="88" h="43" x="0" y="43" layer="0" colour="#C05B28" size="16.18">
    <point x="1.5" y="73.5" pressure="0.74"/>
    <point x="9.45" y="74.98" pressure="0.82"/>
    <point x="17.54" y="75.07" pressure="0.9"/>
    <point x="25.56" y="74.02" pressure="0.95"/>
    <point x="32.92" y="70.66" pressure="0.99"/>
    <point x="40.96" y="69.76" pressure="1.0"/>
    <point x="48.91" y="68.25" pressure="0.99"/>
    <point x="56.09" y="64.52" pressure="0.95"/>
    <point x="63.43" y="61.11" pressure="0.9"/>
    <point x="70.82" y="57.82" pressure="0.82"/>
    <point x="77.9" y="53.92" pressure="0.74"/>
  </stroke>
  <stroke id="136" atlas="0" sx="881" sy="0" w="36" h="97" x="52" y="95" layer="0" colour="#901808" size="16.18">
    <point x="74.5" y="181.5" pressure="0.74"/>
    <point x="71.2" y="174.11" pressure="0.82"/>
    <point x="68.09" y="166.65" pressure="0.9"/>
    <point x="65.39" y="159.02" pressure="0.95"/>
    <point x="63.79" y="151.09" pressure="0.99"/>
    <point x="64.05" y="143.0" pressure="1.0"/>
    <point x="65.74" y="135.09" pressure="0.99"/>
    <point x="68.6" y="127.52" pressure="0.95"/>
    <point x="72.55" y="120.46" pressure="0.9"/>
    <point x="74.09" y="112.52" pressure="0.82"/>
    <point x="77.62" y="105.24" pressure="0.74"/>
  </stroke>
  <stroke id="137" atlas="0" sx="1266" sy="388" w="40" h="26" x="0" y="202" layer="0" colour="#D7A478" size="16.18">
    <point x="29.5" y="213.5" pressure="0.81"/>
    <point x="21.43" y="214.0" pressure="0.98"/>
    <point x="13.36" y="214.67" pressure="0.98"/>
    <point x="5.76" y="217.43" pressure="0.81"/>
  </stroke>
  <stroke id="138" atlas="0" sx="346" sy="0" w="26" h="102" x="217" y="88" layer="0" colour="#A82C10" size="16.18">
    <point x="231.5" y="98.5" pressure="0.74"/>
    <point x="231.37" y="106.59" pressure="0.82"/>
    <point x="231.86" y="114.66" pressure="0.9"/>
    <point x="231.67" y="122.75" pressure="0.95"/>
    <point x="230.56" y="130.77" pressure="0.99"/>
    <point x="229.22" y="138.74" pressure="1.0"/>
    <point x="229.1" y="146.83" pressure="0.99"/>
    <point x="229.29" y="154.92" pressure="0.95"/>
    <point x="229.73" y="163.0" pressure="0.9"/>
    <point x="229.08" y="171.06" pressure="0.82"/>
    <point x="229.5" y="179.14" pressure="0.74"/>
  </stroke>
  <stroke id="139" atlas="0" sx="1000" sy="139" w="69" h="77" x="161" y="47" layer="0" colour="#DC8848" size="16.18">
    <point x="171.5" y="57.5" pressure="0.74"/>
    <point x="178.95" y="60.64" pressure="0.82"/>
    <point x="186.31" y="64.0" pressure="0.9"/>
    <point x="193.46" y="67.79" pressure="0.95"/>
    <point x="200.3" y="72.12" pressure="0.99"/>
    <point x="206.7" y="77.07" pressure="1.0"/>
    <point x="212.17" y="83.02" pressure="0.99"/>
    <point x="216.23" y="90.02" pressure="0.95"/>
    <point x="218.54" y="97.78" pressure="0.9"/>
    <point x="219.23" y="105.84" pressure="0.82"/>
    <point x="218.24" y="113.86" pressure="0.74"/>
  </stroke>
  <stroke id="140" atlas="0" sx="137" sy="227" w="85" h="66" x="81" y="55" layer="0" colour="#A7461A" size="16.18">
    <point x="155.5" y="65.5" pressure="0.74"/>
    <point x="147.45" y="66.33" pressure="0.81"/>
    <point x="139.4" y="67.14" pressure="0.88"/>
    <point x="131.39" y="68.24" pressure="0.94"/>
    <point x="123.44" y="69.73" pressure="0.98"/>
    <point x="115.82" y="72.46" pressure="1.0"/>
    <point x="108.73" y="76.36" pressure="1.0"/>
    <point x="102.36" y="81.35" pressure="0.98"/>
    <point x="97.41" y="87.75" pressure="0.94"/>
    <point x="93.49" y="94.82" pressure="0.88"/>
    <point x="91.52" y="102.67" pressure="0.81"/>
    <point x="91.61" y="110.76" pressure="0.74"/>
  </stroke>
  <stroke id="141" atlas="0" sx="0" sy="139" w="73" h="87" x="14" y="153" layer="0" colour="#391208" size="16.18">
    <point x="76.5" y="235.5" pressure="0.74"/>
    <point x="71.52" y="229.12" pressure="0.81"/>
    <point x="66.15" y="223.07" pressure="0.88"/>
    <point x="60.65" y="217.14" pressure="0.94"/>
    <point x="55.15" y="211.21" pressure="0.98"/>
    <point x="49.79" y="205.15" pressure="1.0"/>
    <point x="44.62" y="198.92" pressure="1.0"/>
    <point x="39.83" y="192.41" pressure="0.98"/>
    <point x="35.34" y="185.68" pressure="0.94"/>
    <point x="31.15" y="178.76" pressure="0.88"/>
    <point x="27.57" y="171.5" pressure="0.81"/>
    <point x="24.53" y="164.01" pressure="0.74"/>
  </stroke>
  <stroke id="142" atlas="0" sx="1232" sy="0" w="53" h="94" x="93" y="90" layer="0" colour="#3C0A05" size="16.18">
    <point x="135.5" y="173.5" pressure="0.74"/>
    <point x="131.29" y="166.59" pressure="0.82"/>
    <point x="127.0" y="159.73" pressure="0.9"/>
    <point x="124.47" y="152.05" pressure="0.95"/>
    <point x="122.55" y="144.19" pressure="0.99"/>
    <point x="119.19" y="136.83" pressure="1.0"/>
    <point x="117.01" y="129.04" pressure="0.99"/>
    <point x="115.76" y="121.05" pressure="0.95"/>
    <point x="112.55" y="113.62" pressure="0.9"/>
    <point x="108.25" y="106.77" pressure="0.82"/>
    <point x="103.37" y="100.32" pressure="0.74"/>
  </stroke>
  <stroke id="143" atlas="0" sx="0" sy="0" w="65" h="138" x="247" y="38" layer="0" colour="#D2834F" size="16.18">
    <point x="301.5" y="48.5" pressure="0.73"/>
    <point x="295.81" y="54.25" pressure="0.78"/>
    <point x="290.47" y="60.32" pressure="0.83"/>
    <point x="286.45" y="67.35" pressure="0.88"/>
    <point x="281.61" y="73.83" pressure="0.92"/>
    <point x="278.17" y="81.15" pressure="0.96"/>
    <point x="274.54" y="88.38" pressure="0.98"/>
    <point x="271.77" y="95.98" pressure="0.99"/>
    <point x="267.46" y="102.83" pressure="1.0"/>
    <point x="262.9" y="109.51" pressure="0.99"/>
    <point x="260.65" y="117.28" pressure="0.98"/>
    <point x="259.89" y="125.34" pressure="0.96"/>
    <point x="259.54" y="133.42" pressure="0.92"/>
    <point x="259.39" y="141.51" pressure="0.88"/>
    <point x="259.29" y="149.6" pressure="0.83"/>
    <point x="259.31" y="157.69" pressure="0.78"/>
    <point x="257.56" y="165.59" pressure="0.73"/>
  </stroke>
  <stroke id="144" atlas="0" sx="133" sy="139" w="68" h="86" x="28" y="18" layer="0" colour="#B23617" size="16.18">
    <point x="38.5" y="93.5" pressure="0.74"/>
    <point x="43.01" y="86.78" pressure="0.82"/>
    <point x="47.76" y="80.24" pressure="0.9"/>
    <point x="52.06" y="73.38" pressure="0.95"/>
    <point x="56.66" y="66.73" pressure="0.99"/>
    <point x="62.01" y="60.66" pressure="1.0"/>
    <point x="68.2" y="55.45" pressure="0.99"/>
    <point x="73.98" y="49.79" pressure="0.95"/>
    <point x="78.03" y="42.79" pressure="0.9"/>
    <point x="81.66" y="35.56" pressure="0.82"/>
    <point x="85.8" y="28.61" pressure="0.74"/>
  </stroke>
  <stroke id="145" atlas="0" sx="652" sy="0" w="29" h="100" x="4" y="76" layer="0" colour="#9D5F39" size="16.18">
    <point x="21.5" y="165.5" pressure="0.74"/>
    <point x="19.11" y="157.77" pressure="0.82"/>
    <point x="17.19" y="149.91" pressure="0.9"/>
    <point x="15.72" y="141.96" pressure="0.95"/>
    <point x="15.53" y="133.87" pressure="0.99"/>
    <point x="17.07" y="125.93" pressure="1.0"/>
    <point x="16.42" y="117.86" pressure="0.99"/>
    <point x="18.14" y="109.96" pressure="0.95"/>
    <point x="17.31" y="101.91" pressure="0.9"/>
    <point x="18.9" y="93.98" pressure="0.82"/>
    <point x="22.13" y="86.56" pressure="0.74"/>
  </stroke>
  <stroke id="146" atlas="0" sx="760" sy="0" w="41" h="98" x="212" y="107" layer="0" colour="#A8290F" size="16.18">
    <point x="240.5" y="117.5" pressure="0.74"/>
    <point x="241.65" y="125.51" pressure="0.82"/>
    <point x="241.3" y="133.59" pressure="0.9"/>
    <point x="239.5" y="141.48" pressure="0.95"/>
    <point x="238.52" y="149.51" pressure="0.99"/>
    <point x="236.82" y="157.42" pressure="1.0"/>
    <point x="234.46" y="165.15" pressure="0.99"/>
    <point x="229.92" y="171.85" pressure="0.95"/>
    <point x="227.14" y="179.44" pressure="0.9"/>
    <point x="224.79" y="187.19" pressure="0.82"/>
    <point x="222.25" y="194.87" pressure="0.74"/>
  </stroke>
  <stroke id="147" atlas="0" sx="1773" sy="139" w="83" h="69" x="10" y="0" layer="0" colour="#C45F27" size="16.18">
    <point x="82.5" y="6.5" pressure="0.74"/>
    <point x="76.56" y="11.99" pressure="0.82"/>
    <point x="70.72" y="17.59" pressure="0.9"/>
    <point x="64.97" y="23.29" pressure="0.95"/>
    <point x="59.17" y="28.92" pressure="0.99"/>
    <point x="53.14" y="34.31" pressure="1.0"/>
    <point x="46.29" y="38.62" pressure="0.99"/>
    <point x="39.49" y="43.01" pressure="0.95"/>
    <point x="32.89" y="47.68" pressure="0.9"/>
    <point x="26.38" y="52.48" pressure="0.82"/>
    <point x="20.54" y="58.09" pressure="0.74"/>
  </stroke>
  <stroke id="148" atlas="0" sx="447" sy="346" w="41" h="40" x="0" y="63" layer="0" colour="#A75026" size="16.18">
    <point x="30.5" y="73.5" pressure="0.79"/>
    <point x="23.92" y="78.21" pressure="0.94"/>
    <point x="17.39" y="82.98" pressure="1.0"/>
    <point x="10.68" y="87.5" pressure="0.94"/>
    <point x="3.92" y="91.95" pressure="0.79"/>
  </stroke>
  <stroke id="149" atlas="0" sx="1803" sy="388" w="24" h="23" x="296" y="102" layer="0" colour="#BF7748" size="16.18">
    <point x="307.5" y="113.5" pressure="0.91"/>
    <point x="315.59" y="113.34" pressure="0.91"/>
  </stroke>
  <stroke id="150" atlas="0" sx="1532" sy="346" w="99" h="33" x="87" y="53" layer="0" colour="#BB5722" size="16.18">
    <point x="175.5" y="71.5" pressure="0.74"/>
    <point x="167.68" y="69.43" pressure="0.82"/>
    <point x="159.82" y="67.53" pressure="0.9"/>
    <point x="151.85" y="66.14" pressure="0.95"/>
    <point x="143.81" y="65.19" pressure="0.99"/>
    <point x="135.73" y="64.9" pressure="1.0"/>
    <point x="127.64" y="65.11" pressure="0.99"/>
    <point x="119.61" y="66.07" pressure="0.95"/>
    <point x="111.74" y="67.97" pressure="0.9"/>
    <point x="104.25" y="71.02" pressure="0.82"/>
    <point x="97.52" y="75.51" pressure="0.74"/>
  </stroke>
  <stroke id="151" atlas="0" sx="319" sy="294" w="95" h="47" x="49" y="63" layer="0" colour="#E89338" size="16.18">
    <point x="133.5" y="95.5" pressure="0.74"/>
    <point x="125.65" y="97.46" pressure="0.82"/>
    <point x="117.67" y="98.76" pressure="0.9"/>
    <point x="109.58" y="98.86" pressure="0.95"/>
    <point x="101.56" y="97.77" pressure="0.99"/>
    <point x="93.85" y="95.33" pressure="1.0"/>
    <point x="86.58" y="91.77" pressure="0.99"/>
    <point x="79.87" y="87.26" pressure="0.95"/>
    <point x="72.91" y="83.14" pressure="0.9"/>
    <point x="66.15" y="78.7" pressure="0.82"/>
    <point x="59.6" y="73.94" pressure="0.74"/>
  </stroke>
  <stroke id="152" atlas="0" sx="1122" sy="0" w="55" h="94" x="212" y="5" layer="0" colour="#CA6E38" size="16.18">
    <point x="256.5" y="15.5" pressure="0.74"/>
    <point x="252.82" y="22.71" pressure="0.82"/>
    <point x="249.37" y="30.02" pressure="0.9"/>
    <point x="245.1" y="36.89" pressure="0.95"/>
    <point x="240.1" y="43.26" pressure="0.99"/>
    <point x="237.29" y="50.84" pressure="1.0"/>
    <point x="234.94" y="58.58" pressure="0.99"/>
    <point x="232.58" y="66.32" pressure="0.95"/>
    <point x="229.98" y="73.98" pressure="0.9"/>
    <point x="226.37" y="81.22" pressure="0.82"/>
    <point x="222.96" y="88.56" pressure="0.74"/>
  </stroke>
  <stroke id="153" atlas="0" sx="1062" sy="388" w="28" h="27" x="292" y="121" layer="0" colour="#A8562E" size="16.18">
    <point x="303.5" y="132.5" pressure="0.85"/>
    <point x="311.42" y="134.14" pressure="1.0"/>
    <point x="319.13" y="136.59" pressure="0.85"/>
  </stroke>
  <stroke id="154" atlas="0" sx="258" sy="0" w="45" h="105" x="72" y="1" layer="0" colour="#AE2E13" size="16.18">
    <point x="82.5" y="95.5" pressure="0.74"/>
    <point x="87.16" y="88.89" pressure="0.81"/>
    <point x="90.0" y="81.31" pressure="0.88"/>
    <point x="91.41" y="73.35" pressure="0.94"/>
    <point x="91.58" y="65.26" pressure="0.98"/>
    <point x="91.83" y="57.17" pressure="1.0"/>
    <point x="92.39" y="49.1" pressure="1.0"/>
    <point x="93.54" y="41.09" pressure="0.98"/>
    <point x="95.47" y="33.24" pressure="0.94"/>
    <point x="98.34" y="25.67" pressure="0.88"/>
    <point x="102.15" y="18.54" pressure="0.81"/>
    <point x="106.92" y="12.0" pressure="0.74"/>
  </stroke>
  <stroke id="155" atlas="0" sx="415" sy="294" w="44" h="47" x="276" y="0" layer="0" colour="#EA9158" size="16.18">
    <point x="286.5" y="10.5" pressure="0.78"/>
    <point x="293.19" y="15.06" pressure="0.91"/>
    <point x="300.41" y="18.7" pressure="0.99"/>
    <point x="306.66" y="23.83" pressure="0.99"/>
    <point x="311.9" y="30.0" pressure="0.91"/>
    <point x="316.96" y="36.31" pressure="0.78"/>
  </stroke>
  <stroke id="156" atlas="0" sx="369" sy="139" w="77" h="85" x="243" y="0" layer="0" colour="#D97941" size="16.18">
    <point x="253.5" y="74.5" pressure="0.73"/>
    <point x="261.13" y="71.8" pressure="0.8"/>
    <point x="268.76" y="69.12" pressure="0.86"/>
    <point x="276.37" y="66.39" pressure="0.91"/>
    <point x="283.58" y="62.72" pressure="0.95"/>
    <point x="290.59" y="58.68" pressure="0.98"/>
    <point x="296.57" y="53.22" pressure="1.0"/>
    <point x="302.36" y="47.58" pressure="1.0"/>
    <point x="307.92" y="41.7" pressure="0.98"/>
    <point x="311.44" y="34.42" pressure="0.95"/>
    <point x="312.78" y="26.44" pressure="0.91"/>
    <point x="312.96" y="18.35" pressure="0.86"/>
    <point x="313.78" y="10.3" pressure="0.8"/>
    <point x="314.14" y="2.22" pressure="0.73"/>
  </stroke>
  <stroke id="157" atlas="0" sx="1390" sy="0" w="40" h="94" x="35" y="94" layer="0" colour="#AC290F" size="16.18">
    <point x="48.5" y="104.5" pressure="0.74"/>
    <point x="53.61" y="110.77" pressure="0.82"/>
    <point x="58.72" y="117.04" pressure="0.9"/>
    <point x="61.78" y="124.53" pressure="0.95"/>
    <point x="63.03" y="132.52" pressure="0.99"/>
    <point x="62.07" y="140.56" pressure="1.0"/>
    <point x="59.47" y="148.22" pressure="0.99"/>
    <point x="55.8" y="155.43" pressure="0.95"/>
    <point x="52.21" y="162.68" pressure="0.9"/>
    <point x="48.68" y="169.96" pressure="0.82"/>
    <point x="45.68" y="177.47" pressure="0.74"/>
  </stroke>
  <stroke id="158" atlas="0" sx="1487" sy="420" w="13" h="7" x="249" y="0" layer="1" colour="#D0773E" size="8.08">
    <point x="255.5" y="0.5" pressure="1.0"/>
  </stroke>
  <stroke id="159" atlas="0" sx="1388" sy="388" w="62" h="25" x="249" y="0" layer="1" colour="#B56433" size="8.08">
    <point x="255.5" y="6.5" pressure="0.73"/>
    <point x="259.46" y="7.31" pressure="0.8"/>
    <point x="263.5" y="7.29" pressure="0.86"/>
    <point x="267.46" y="8.08" pressure="0.91"/>
    <point x="271.17" y="9.68" pressure="0.95"/>
    <point x="274.98" y="11.03" pressure="0.98"/>
    <point x="278.18" y="13.5" pressure="1.0"/>
    <point x="281.97" y="14.89" pressure="1.0"/>
    <point x="285.67" y="16.52" pressure="0.98"/>
    <point x="289.67" y="17.07" pressure="0.95"/>
    <point x="293.7" y="16.86" pressure="0.91"/>
    <point x="297.74" y="16.86" pressure="0.86"/>
    <point x="301.73" y="17.5" pressure="0.8"/>
    <point x="305.38" y="19.24" pressure="0.73"/>
  </stroke>
  <stroke id="160" atlas="0" sx="1266" sy="227" w="29" h="57" x="275" y="148" layer="1" colour="#7F3B1E" size="8.08">
    <point x="296.5" y="154.5" pressure="0.74"/>
    <point x="297.18" y="158.48" pressure="0.81"/>
    <point x="297.44" y="162.51" pressure="0.87"/>
    <point x="297.04" y="166.53" pressure="0.92"/>
    <point x="295.67" y="170.33" pressure="0.97"/>
    <point x="294.86" y="174.29" pressure="0.99"/>
    <point x="292.97" y="177.86" pressure="1.0"/>
    <point x="290.64" y="181.17" pressure="0.99"/>
    <point x="289.31" y="184.98" pressure="0.97"/>
    <point x="287.65" y="188.66" pressure="0.92"/>
    <point x="285.56" y="192.12" pressure="0.87"/>
    <point x="283.26" y="195.44" pressure="0.81"/>
    <point x="280.71" y="198.57" pressure="0.74"/>
  </stroke>
  <stroke id="161" atlas="0" sx="0" sy="294" w="20" h="51" x="240" y="156" layer="1" colour="#B23313" size="8.08">
    <point x="246.5" y="162.5" pressure="0.74"/>
    <point x="247.59" y="166.39" pressure="0.82"/>
    <point x="249.39" y="170.01" pressure="0.9"/>
    <point x="250.78" y="173.8" pressure="0.95"/>
    <point x="251.42" y="177.79" pressure="0.99"/>
    <point x="252.91" y="181.55" pressure="1.0"/>
    <point x="253.47" y="185.55" pressure="0.99"/>
    <point x="253.15" y="189.57" pressure="0.95"/>
    <point x="251.99" y="193.44" pressure="0.9"/>
    <point x="249.75" y="196.81" pressure="0.82"/>
    <point x="248.54" y="200.66" pressure="0.74"/>
  </stroke>
  <stroke id="162" atlas="0" sx="662" sy="294" w="33" h="46" x="162" y="171" layer="1" colour="#A88664" size="8.08">
    <point x="188.5" y="177.5" pressure="0.74"/>
    <point x="185.15" y="179.76" pressure="0.82"/>
    <point x="182.0" y="182.29" pressure="0.9"/>
    <point x="178.91" y="184.89" pressure="0.95"/>
    <point x="176.57" y="188.19" pressure="0.99"/>
    <point x="175.2" y="191.98" pressure="1.0"/>
    <point x="172.76" y="195.21" pressure="0.99"/>
    <point x="171.45" y="199.03" pressure="0.95"/>
    <point x="171.35" y="203.07" pressure="0.9"/>
    <point x="170.17" y="206.93" pressure="0.82"/>
    <point x="168.36" y="210.54" pressure="0.74"/>
  </stroke>
  <stroke id="163" atlas="0" sx="683" sy="420" w="24" h="16" x="296" y="53" layer="1" colour="#AD6B42" size="8.08">
    <point x="302.5" y="62.5" pressure="0.79"/>
    <point x="305.92" y="60.35" pressure="0.94"/>
    <point x="309.83" y="59.33" pressure="1.0"/>
    <point x="313.86" y="59.54" pressure="0.94"/>
    <point x="317.66" y="60.92" pressure="0.79"/>
  </stroke>
  <stroke id="164" atlas="0" sx="263" sy="294" w="27" h="48" x="238" y="160" layer="1" colour="#AC2E11" size="8.08">
    <point x="244.5" y="166.5" pressure="0.74"/>
    <point x="247.52" y="169.18" pressure="0.82"/>
    <point x="250.48" y="171.93" pressure="0.9"/>
    <point x="252.65" y="175.34" pressure="0.95"/>
    <point x="255.09" y="178.56" pressure="0.99"/>
    <point x="256.65" y="182.29" pressure="1.0"/>
    <point x="257.21" y="186.29" pressure="0.99"/>
    <point x="257.79" y="190.28" pressure="0.95"/>
    <point x="258.24" y="194.3" pressure="0.9"/>
    <point x="258.17" y="198.34" pressure="0.82"/>
    <point x="257.63" y="202.34" pressure="0.74"/>
  </stroke>
  <stroke id="165" atlas="0" sx="855" sy="388" w="68" h="28" x="107" y="34" layer="1" colour="#C0844F" size="8.08">
    <point x="113.5" y="55.5" pressure="0.73"/>
    <point x="116.36" y="52.64" pressure="0.79"/>
    <point x="119.41" y="50.0" pressure="0.84"/>
    <point x="122.66" y="47.6" pressure="0.89"/>
    <point x="126.06" y="45.42" pressure="0.93"/>
    <point x="129.62" y="43.5" pressure="0.96"/>
    <point x="133.38" y="42.03" pressure="0.99"/>
    <point x="137.29" y="41.02" pressure="1.0"/>
    <point x="141.28" y="40.39" pressure="1.0"/>
    <point x="145.31" y="40.05" pressure="0.99"/>
    <point x="149.35" y="40.03" pressure="0.96"/>
    <point x="153.38" y="40.26" pressure="0.93"/>
    <point x="157.4" y="40.71" pressure="0.89"/>
    <point x="161.4" y="41.3" pressure="0.84"/>
    <point x="165.36" y="42.08" pressure="0.79"/>
    <point x="169.27" y="43.08" pressure="0.73"/>
  </stroke>
  <stroke id="166" atlas="0" sx="254" sy="420" w="52" h="18" x="137" y="46" layer="1" colour="#B8753C" size="8.08">
    <point x="143.5" y="53.5" pressure="0.74"/>
    <point x="147.52" y="53.09" pressure="0.82"/>
    <point x="151.54" y="52.75" pressure="0.9"/>
    <point x="155.58" y="52.59" pressure="0.95"/>
    <point x="159.62" y="52.62" pressure="0.99"/>
    <point x="163.65" y="52.91" pressure="1.0"/>
    <point x="167.65" y="53.5" pressure="0.99"/>
    <point x="171.6" y="54.36" pressure="0.95"/>
    <point x="175.48" y="55.48" pressure="0.9"/>
    <point x="179.28" y="56.85" pressure="0.82"/>
    <point x="183.0" y="58.43" pressure="0.74"/>
  </stroke>
  <stroke id="167" atlas="0" sx="460" sy="294" w="36" h="47" x="14" y="0" layer="1" colour="#322314" size="8.08">
    <point x="43.5" y="0.5" pressure="0.74"/>
    <point x="42.61" y="4.44" pressure="0.81"/>
    <point x="41.95" y="8.43" pressure="0.87"/>
    <point x="40.22" y="12.07" pressure="0.92"/>
    <point x="38.78" y="15.85" pressure="0.97"/>
    <point x="37.38" y="19.64" pressure="0.99"/>
    <point x="35.68" y="23.31" pressure="1.0"/>
    <point x="33.63" y="26.79" pressure="0.99"/>
    <point x="31.28" y="30.07" pressure="0.97"/>
    <point x="28.59" y="33.09" pressure="0.92"/>
    <point x="25.82" y="36.02" pressure="0.87"/>
    <point x="22.85" y="38.77" pressure="0.81"/>
    <point x="19.73" y="41.34" pressure="0.74"/>
  </stroke>
  <stroke id="168" atlas="0" sx="1399" sy="346" w="42" h="35" x="278" y="200" layer="1" colour="#8E4B25" size="8.08">
    <point x="317.5" y="206.5" pressure="0.74"/>
    <point x="314.0" y="208.52" pressure="0.82"/>
    <point x="310.58" y="210.67" pressure="0.9"/>
    <point x="307.41" y="213.17" pressure="0.95"/>
    <point x="304.27" y="215.72" pressure="0.99"/>
    <point x="301.08" y="218.19" pressure="1.0"/>
    <point x="297.71" y="220.42" pressure="0.99"/>
    <point x="294.53" y="222.92" pressure="0.95"/>
    <point x="291.54" y="225.64" pressure="0.9"/>
    <point x="287.89" y="227.36" pressure="0.82"/>
    <point x="284.07" y="228.69" pressure="0.74"/>
  </stroke>
  <stroke id="169" atlas="0" sx="497" sy="294" w="33" h="47" x="248" y="95" layer="1" colour="#BB713F" size="8.08">
    <point x="274.5" y="135.5" pressure="0.74"/>
    <point x="271.28" y="133.06" pressure="0.82"/>
    <point x="268.62" y="130.02" pressure="0.9"/>
    <point x="266.91" y="126.36" pressure="0.95"/>
    <point x="265.43" y="122.6" pressure="0.99"/>
    <point x="264.09" y="118.79" pressure="1.0"/>
    <point x="262.32" y="115.16" pressure="0.99"/>
    <point x="260.35" y="111.63" pressure="0.95"/>
    <point x="258.32" y="108.14" pressure="0.9"/>
    <point x="256.25" y="104.67" pressure="0.82"/>
    <point x="254.18" y="101.2" pressure="0.74"/>
  </stroke>
  <stroke id="170" atlas="0" sx="1011" sy="388" w="50" h="27" x="180" y="206" layer="1" colour="#BB4325" size="8.08">
    <point x="186.5" y="226.5" pressure="0.74"/>
    <point x="190.36" y="225.32" pressure="0.82"/>
    <point x="194.22" y="224.13" pressure="0.9"/>
    <point x="198.07" y="222.9" pressure="0.95"/>
    <point x="201.9" y="221.61" pressure="0.99"/>
    <point x="205.7" y="220.24" pressure="1.0"/>
    <point x="209.47" y="218.79" pressure="0.99"/>
    <point x="213.19" y="217.22" pressure="0.95"/>
    <point x="216.89" y="215.59" pressure="0.9"/>
    <point x="220.56" y="213.9" pressure="0.82"/>
    <point x="224.21" y="212.17" pressure="0.74"/>
  </stroke>
  <stroke id="171" atlas="0" sx="1215" sy="388" w="50" h="26" x="152" y="51" layer="1" colour="#CB6B2A" size="8.08">
    <point x="158.5" y="57.5" pressure="0.74"/>
    <point x="162.49" y="58.14" pressure="0.82"/>
    <point x="166.47" y="58.82" pressure="0.9"/>
    <point x="170.43" y="59.62" pressure="0.95"/>
    <point x="174.35" y="60.58" pressure="0.99"/>
    <point x="178.23" y="61.73" pressure="1.0"/>
    <point x="182.04" y="63.08" pressure="0.99"/>
    <point x="185.75" y="64.66" pressure="0.95"/>
    <point x="189.37" y="66.46" pressure="0.9"/>
    <point x="192.86" y="68.49" pressure="0.82"/>
    <point x="196.22" y="70.74" pressure="0.74"/>
  </stroke>
  <stroke id="172" atlas="0" sx="167" sy="388" w="60" h="31" x="235" y="94" layer="1" colour="#BF3112" size="8.08">
    <point x="241.5" y="100.5" pressure="0.73"/>
    <point x="245.53" y="100.25" pressure="0.8"/>
    <point x="249.49" y="101.04" pressure="0.86"/>
    <point x="253.14" y="102.78" pressure="0.91"/>
    <point x="256.48" y="105.06" pressure="0.95"/>
    <point x="259.55" y="107.68" pressure="0.98"/>
    <point x="262.48" y="110.47" pressure="1.0"/>
    <point x="265.56" y="113.08" pressure="1.0"/>
    <point x="269.09" y="115.04" pressure="0.98"/>
    <point x="273.0" y="116.06" pressure="0.95"/>
    <point x="277.04" y="116.21" pressure="0.91"/>
    <point x="281.02" y="116.89" pressure="0.86"/>
    <point x="284.69" y="118.57" pressure="0.8"/>
    <point x="288.71" y="119.05" pressure="0.73"/>
  </stroke>
  <stroke id="173" atlas="0" sx="1095" sy="420" w="7" h="13" x="0" y="19" layer="1" colour="#26170F" size="8.08">
    <point x="0.5" y="25.5" pressure="1.0"/>
  </stroke>
  <stroke id="174" atlas="0" sx="1354" sy="346" w="44" h="35" x="0" y="120" layer="1" colour="#C48152" size="8.08">
    <point x="4.5" y="145.5" pressure="0.74"/>
    <point x="8.36" y="146.69" pressure="0.81"/>
    <point x="12.2" y="147.94" pressure="0.88"/>
    <point x="16.24" y="148.12" pressure="0.94"/>
    <point x="20.15" y="147.11" pressure="0.98"/>
    <point x="23.67" y="145.12" pressure="1.0"/>
    <point x="26.82" y="142.6" pressure="1.0"/>
    <point x="29.65" y="139.71" pressure="0.98"/>
    <point x="31.76" y="136.27" pressure="0.94"/>
    <point x="33.35" y="132.55" pressure="0.88"/>
    <point x="34.99" y="128.86" pressure="0.81"/>
    <point x="37.67" y="125.84" pressure="0.74"/>
  </stroke>
  <stroke id="175" atlas="0" sx="1697" sy="294" w="65" h="42" x="72" y="198" layer="1" colour="#0B0100" size="8.08">
    <point x="130.5" y="204.5" pressure="0.73"/>
    <point x="126.58" y="205.49" pressure="0.78"/>
    <point x="122.63" y="206.34" pressure="0.83"/>
    <point x="118.66" y="207.07" pressure="0.88"/>
    <point x="114.62" y="207.21" pressure="0.92"/>
    <point x="110.78" y="208.45" pressure="0.96"/>
    <point x="107.3" y="210.5" pressure="0.98"/>
    <point x="104.18" y="213.07" pressure="0.99"/>
    <point x="101.53" y="216.12" pressure="1.0"/>
    <point x="99.82" y="219.78" pressure="0.99"/>
    <point x="98.15" y="223.46" pressure="0.98"/>
    <point x="95.45" y="226.46" pressure="0.96"/>
    <point x="92.02" y="228.6" pressure="0.92"/>
    <point x="89.1" y="231.4" pressure="0.88"/>
    <point x="85.66" y="233.51" pressure="0.83"/>
    <point x="81.78" y="234.62" pressure="0.78"/>
    <point x="77.74" y="234.64" pressure="0.73"/>
  </stroke>
  <stroke id="176" atlas="0" sx="755" sy="420" w="55" h="14" x="16" y="0" layer="1" colour="#342414" size="8.08">
    <point x="22.5" y="2.5" pressure="0.74"/>
    <point x="26.49" y="3.14" pressure="0.81"/>
    <point x="30.48" y="3.75" pressure="0.88"/>
    <point x="34.45" y="4.49" pressure="0.94"/>
    <point x="38.23" y="5.94" pressure="0.98"/>
    <point x="42.1" y="7.09" pressure="1.0"/>
    <point x="46.08" y="7.76" pressure="1.0"/>
    <point x="50.11" y="7.49" pressure="0.98"/>
    <point x="54.02" y="6.46" pressure="0.94"/>
    <point x="57.73" y="4.87" pressure="0.88"/>
    <point x="61.34" y="3.04" pressure="0.81"/>
    <point x="64.91" y="1.15" pressure="0.74"/>
  </stroke>
  <stroke id="177" atlas="0" sx="1469" sy="420" w="17" h="7" x="162" y="233" layer="1" colour="#000000" size="8.08">
    <point x="168.5" y="239.5" pressure="0.91"/>
    <point x="172.52" y="239.89" pressure="0.91"/>
  </stroke>
  <stroke id="178" atlas="0" sx="669" sy="388" w="74" h="29" x="128" y="95" layer="1" colour="#E59649" size="8.08">
    <point x="195.5" y="101.5" pressure="0.73"/>
    <point x="191.9" y="103.34" pressure="0.78"/>
    <point x="188.24" y="105.04" pressure="0.83"/>
    <point x="184.57" y="106.73" pressure="0.88"/>
    <point x="180.88" y="108.37" pressure="0.92"/>
    <point x="177.27" y="110.2" pressure="0.96"/>
    <point x="173.62" y="111.92" pressure="0.98"/>
    <point x="169.88" y="113.44" pressure="0.99"/>
    <point x="166.05" y="114.73" pressure="1.0"/>
    <point x="162.16" y="115.82" pressure="0.99"/>
    <point x="158.22" y="116.71" pressure="0.98"/>
    <point x="154.23" y="117.38" pressure="0.96"/>
    <point x="150.22" y="117.81" pressure="0.92"/>
    <point x="146.18" y="118.03" pressure="0.88"/>
    <point x="142.14" y="118.05" pressure="0.83"/>
    <point x="138.1" y="117.99" pressure="0.78"/>
    <point x="134.06" y="118.05" pressure="0.73"/>
  </stroke>
  <stroke id="179" atlas="0" sx="1077" sy="420" w="8" h="13" x="0" y="136" layer="1" colour="#AE7147" size="8.08">
    <point x="1.5" y="142.5" pressure="1.0"/>
  </stroke>
  <stroke id="180" atlas="0" sx="276" sy="388" w="47" h="31" x="159" y="142" layer="1" colour="#200501" size="8.08">
    <point x="165.5" y="166.5" pressure="0.74"/>
    <point x="167.85" y="163.21" pressure="0.82"/>
    <point x="170.46" y="160.13" pressure="0.9"/>
    <point x="173.51" y="157.48" pressure="0.95"/>
    <point x="177.08" y="155.59" pressure="0.99"/>
    <point x="180.99" y="154.56" pressure="1.0"/>
    <point x="185.03" y="154.48" pressure="0.99"/>
    <point x="188.96" y="153.56" pressure="0.95"/>
    <point x="192.75" y="152.17" pressure="0.9"/>
    <point x="196.47" y="150.58" pressure="0.82"/>
    <point x="199.62" y="148.05" pressure="0.74"/>
  </stroke>
  <stroke id="181" atlas="0" sx="1739" sy="227" w="33" h="53" x="254" y="48" layer="1" colour="#B76A3B" size="8.08">
    <point x="260.5" y="94.5" pressure="0.74"/>
    <point x="260.45" y="90.46" pressure="0.81"/>
    <point x="260.45" y="86.42" pressure="0.87"/>
    <point x="261.34" y="82.48" pressure="0.92"/>
    <point x="262.37" y="78.57" pressure="0.97"/>
    <point x="263.02" y="74.59" pressure="0.99"/>
    <point x="264.28" y="70.75" pressure="1.0"/>
    <point x="266.44" y="67.33" pressure="0.99"/>
    <point x="269.43" y="64.62" pressure="0.97"/>
    <point x="272.86" y="62.48" pressure="0.92"/>
    <point x="276.0" y="59.94" pressure="0.87"/>
    <point x="278.71" y="56.94" pressure="0.81"/>
    <point x="281.19" y="53.75" pressure="0.74"/>
  </stroke>
  <stroke id="182" atlas="0" sx="233" sy="294" w="29" h="48" x="79" y="143" layer="1" colour="#120201" size="8.08">
    <point x="101.5" y="149.5" pressure="0.74"/>
    <point x="98.58" y="152.29" pressure="0.82"/>
    <point x="95.63" y="155.05" pressure="0.9"/>
    <point x="93.27" y="158.33" pressure="0.95"/>
    <point x="91.13" y="161.76" pressure="0.99"/>
    <point x="88.97" y="165.17" pressure="1.0"/>
    <point x="87.35" y="168.87" pressure="0.99"/>
    <point x="86.27" y="172.77" pressure="0.95"/>
    <point x="85.65" y="176.76" pressure="0.9"/>
    <point x="85.46" y="180.79" pressure="0.82"/>
    <point x="85.72" y="184.82" pressure="0.74"/>
  </stroke>
  <stroke id="183" atlas="0" sx="307" sy="420" w="51" h="18" x="132" y="147" layer="1" colour="#1C0201" size="8.08">
    <point x="138.5" y="158.5" pressure="0.74"/>
    <point x="141.7" y="156.03" pressure="0.82"/>
    <point x="145.38" y="154.37" pressure="0.9"/>
    <point x="149.38" y="153.76" pressure="0.95"/>
    <point x="153.39" y="154.2" pressure="0.99"/>
    <point x="157.28" y="155.3" pressure="1.0"/>
    <point x="161.24" y="156.1" pressure="0.99"/>
    <point x="165.26" y="156.51" pressure="0.95"/>
    <point x="169.28" y="156.88" pressure="0.9"/>
    <point x="173.23" y="157.76" pressure="0.82"/>
    <point x="177.16" y="158.67" pressure="0.74"/>
  </stroke>
  <stroke id="184" atlas="0" sx="1026" sy="294" w="29" h="45" x="0" y="74" layer="1" colour="#BC7142" size="8.08">
    <point x="4.5" y="112.5" pressure="0.74"/>
    <point x="4.33" y="108.46" pressure="0.82"/>
    <point x="4.6" y="104.43" pressure="0.9"/>
    <point x="5.09" y="100.42" pressure="0.95"/>
    <point x="6.59" y="96.67" pressure="0.99"/>
    <point x="8.77" y="93.27" pressure="1.0"/>
    <point x="11.31" y="90.13" pressure="0.99"/>
    <point x="14.13" y="87.23" pressure="0.95"/>
    <point x="17.07" y="84.47" pressure="0.9"/>
    <point x="20.14" y="81.84" pressure="0.82"/>
    <point x="23.46" y="79.54" pressure="0.74"/>
  </stroke>
  <stroke id="185" atlas="0" sx="1612" sy="388" w="51" h="24" x="173" y="212" layer="1" colour="#9F351D" size="8.08">
    <point x="179.5" y="229.5" pressure="0.74"/>
    <point x="183.46" y="228.7" pressure="0.82"/>
    <point x="187.41" y="227.86" pressure="0.9"/>
    <point x="191.35" y="226.95" pressure="0.95"/>
    <point x="195.27" y="225.98" pressure="0.99"/>
    <point x="199.17" y="224.92" pressure="1.0"/>
    <point x="203.04" y="223.77" pressure="0.99"/>
    <point x="206.89" y="222.53" pressure="0.95"/>
    <point x="210.7" y="221.2" pressure="0.9"/>
    <point x="214.47" y="219.75" pressure="0.82"/>
    <point x="218.2" y="218.2" pressure="0.74"/>
  </stroke>
  <stroke id="186" atlas="0" sx="452" sy="420" w="52" h="16" x="131" y="46" layer="1" colour="#C57C3E" size="8.08">
    <point x="137.5" y="54.5" pressure="0.74"/>
    <point x="141.48" y="53.8" pressure="0.82"/>
    <point x="145.47" y="53.16" pressure="0.9"/>
    <point x="149.47" y="52.61" pressure="0.95"/>
    <point x="153.49" y="52.24" pressure="0.99"/>
    <point x="157.53" y="52.09" pressure="1.0"/>
    <point x="161.57" y="52.18" pressure="0.99"/>
    <point x="165.59" y="52.57" pressure="0.95"/>
    <point x="169.57" y="53.28" pressure="0.9"/>
    <point x="173.48" y="54.28" pressure="0.82"/>
    <point x="177.32" y="55.55" pressure="0.74"/>
  </stroke>
  <stroke id="187" atlas="0" sx="489" sy="346" w="35" h="40" x="159" y="145" layer="1" colour="#1D0301" size="8.08">
    <point x="165.5" y="178.5" pressure="0.74"/>
    <point x="165.27" y="174.47" pressure="0.82"/>
    <point x="166.2" y="170.54" pressure="0.9"/>
    <point x="168.09" y="166.97" pressure="0.95"/>
    <point x="169.15" y="163.07" pressure="0.99"/>
    <point x="170.82" y="159.39" pressure="1.0"/>
    <point x="173.42" y="156.3" pressure="0.99"/>
    <point x="176.72" y="153.96" pressure="0.95"/>
    <point x="180.55" y="152.67" pressure="0.9"/>
    <point x="184.49" y="151.79" pressure="0.82"/>
    <point x="188.4" y="150.76" pressure="0.74"/>
  </stroke>
  <stroke id="188" atlas="0" sx="1103" sy="420" w="7" h="13" x="313" y="83" layer="1" colour="#C87C4C" size="8.08">
    <point x="319.5" y="89.5" pressure="1.0"/>
  </stroke>
  <stroke id="189" atlas="0" sx="77" sy="420" w="27" h="20" x="206" y="0" layer="1" colour="#B45F2E" size="8.08">
    <point x="226.5" y="13.5" pressure="0.78"/>
    <point x="223.16" y="11.22" pressure="0.91"/>
    <point x="219.36" y="9.88" pressure="0.99"/>
    <point x="216.16" y="7.41" pressure="0.99"/>
    <point x="213.82" y="4.11" pressure="0.91"/>
    <point x="212.25" y="0.39" pressure="0.78"/>
  </stroke>
  <stroke id="190" atlas="0" sx="1289" sy="139" w="23" h="75" x="51" y="86" layer="1" colour="#A2290F" size="8.08">
    <point x="66.5" y="92.5" pressure="0.73"/>
    <point x="66.99" y="96.51" pressure="0.78"/>
    <point x="66.58" y="100.53" pressure="0.83"/>
    <point x="66.99" y="104.55" pressure="0.88"/>
    <point x="66.6" y="108.57" pressure="0.92"/>
    <point x="67.29" y="112.55" pressure="0.96"/>
    <point x="67.09" y="116.58" pressure="0.98"/>
    <point x="66.11" y="120.5" pressure="0.99"/>
    <point x="64.59" y="124.24" pressure="1.0"/>
    <point x="62.85" y="127.89" pressure="0.99"/>
    <point x="61.08" y="131.53" pressure="0.98"/>
    <point x="58.68" y="134.77" pressure="0.96"/>
    <point x="57.39" y="138.6" pressure="0.92"/>
    <point x="57.18" y="142.64" pressure="0.88"/>
    <point x="57.18" y="146.68" pressure="0.83"/>
    <point x="58.14" y="150.6" pressure="0.78"/>
    <point x="58.44" y="154.63" pressure="0.73"/>
  </stroke>
  <stroke id="191" atlas="0" sx="1331" sy="420" w="16" h="9" x="97" y="231" layer="1" colour="#090201" size="8.08">
    <point x="106.5" y="237.5" pressure="0.91"/>
    <point x="103.14" y="239.75" pressure="0.91"/>
  </stroke>
  <stroke id="192" atlas="0" sx="1656" sy="227" w="18" h="54" x="242" y="114" layer="1" colour="#BF2F11" size="8.08">
    <point x="249.5" y="120.5" pressure="0.74"/>
    <point x="251.18" y="124.17" pressure="0.81"/>
    <point x="252.43" y="128.01" pressure="0.88"/>
    <point x="252.64" y="132.05" pressure="0.94"/>
    <point x="252.74" y="136.09" pressure="0.98"/>
    <point x="252.74" y="140.13" pressure="1.0"/>
    <point x="253.32" y="144.13" pressure="1.0"/>
    <point x="253.71" y="148.15" pressure="0.98"/>
    <point x="253.55" y="152.18" pressure="0.94"/>
    <point x="252.51" y="156.09" pressure="0.88"/>
    <point x="250.31" y="159.48" pressure="0.81"/>
    <point x="247.55" y="162.42" pressure="0.74"/>
  </stroke>
  <stroke id="193" atlas="0" sx="1090" sy="346" w="38" h="36" x="136" y="174" layer="1" colour="#2B0603" size="8.08">
    <point x="142.5" y="182.5" pressure="0.74"/>
    <point x="146.24" y="180.98" pressure="0.82"/>
    <point x="150.27" y="180.7" pressure="0.9"/>
    <point x="154.23" y="181.51" pressure="0.95"/>
    <point x="157.84" y="183.33" pressure="0.99"/>
    <point x="160.93" y="185.93" pressure="1.0"/>
    <point x="163.47" y="189.07" pressure="0.99"/>
    <point x="164.94" y="192.84" pressure="0.95"/>
    <point x="165.31" y="196.86" pressure="0.9"/>
    <point x="166.92" y="200.57" pressure="0.82"/>
    <point x="168.08" y="204.44" pressure="0.74"/>
  </stroke>
  <stroke id="194" atlas="0" sx="963" sy="227" w="40" h="60" x="246" y="11" layer="1" colour="#D87E49" size="8.08">
    <point x="252.5" y="64.5" pressure="0.73"/>
    <point x="255.15" y="61.45" pressure="0.79"/>
    <point x="257.02" y="57.87" pressure="0.85"/>
    <point x="259.04" y="54.37" pressure="0.9"/>
    <point x="261.68" y="51.31" pressure="0.94"/>
    <point x="264.59" y="48.51" pressure="0.97"/>
    <point x="266.78" y="45.11" pressure="0.99"/>
    <point x="267.79" y="41.2" pressure="1.0"/>
    <point x="268.59" y="37.24" pressure="0.99"/>
    <point x="269.95" y="33.44" pressure="0.97"/>
    <point x="270.46" y="29.43" pressure="0.94"/>
    <point x="272.08" y="25.73" pressure="0.9"/>
    <point x="274.66" y="22.62" pressure="0.85"/>
    <point x="277.14" y="19.43" pressure="0.79"/>
    <point x="280.34" y="16.97" pressure="0.73"/>
  </stroke>
  <stroke id="195" atlas="0" sx="1136" sy="420" w="16" h="11" x="218" y="0" layer="1" colour="#D57235" size="8.08">
    <point x="224.5" y="4.5" pressure="0.91"/>
    <point x="227.3" y="1.58" pressure="0.91"/>
  </stroke>
  <stroke id="196" atlas="0" sx="1284" sy="420" w="16" h="10" x="299" y="0" layer="1" colour="#D89565" size="8.08">
    <point x="305.5" y="3.5" pressure="0.91"/>
    <point x="308.69" y="1.02" pressure="0.91"/>
  </stroke>
  <stroke id="197" atlas="0" sx="1857" sy="139" w="18" h="69" x="19" y="87" layer="1" colour="#A84E26" size="8.08">
    <point x="25.5" y="149.5" pressure="0.73"/>
    <point x="25.17" y="145.47" pressure="0.79"/>
    <point x="25.34" y="141.44" pressure="0.85"/>
    <point x="25.8" y="137.42" pressure="0.9"/>
    <point x="26.13" y="133.4" pressure="0.94"/>
    <point x="26.45" y="129.37" pressure="0.97"/>
    <point x="26.87" y="125.35" pressure="0.99"/>
    <point x="27.16" y="121.32" pressure="1.0"/>
    <point x="27.37" y="117.29" pressure="0.99"/>
    <point x="27.68" y="113.26" pressure="0.97"/>
    <point x="27.97" y="109.23" pressure="0.94"/>
    <point x="28.45" y="105.22" pressure="0.9"/>
    <point x="28.98" y="101.21" pressure="0.85"/>
    <point x="29.62" y="97.22" pressure="0.79"/>
    <point x="30.53" y="93.29" pressure="0.73"/>
  </stroke>
  <stroke id="198" atlas="0" sx="288" sy="346" w="65" h="41" x="0" y="47" layer="1" colour="#A24C23" size="8.08">
    <point x="1.5" y="81.5" pressure="0.73"/>
    <point x="5.35" y="80.28" pressure="0.78"/>
    <point x="9.16" y="78.92" pressure="0.83"/>
    <point x="12.92" y="77.46" pressure="0.88"/>
    <point x="16.57" y="75.72" pressure="0.92"/>
    <point x="20.17" y="73.89" pressure="0.96"/>
    <point x="23.89" y="72.32" pressure="0.98"/>
    <point x="27.6" y="70.71" pressure="0.99"/>
    <point x="31.35" y="69.22" pressure="1.0"/>
    <point x="35.07" y="67.63" pressure="0.99"/>
    <point x="38.76" y="65.98" pressure="0.98"/>
    <point x="42.31" y="64.07" pressure="0.96"/>
    <point x="45.38" y="61.43" pressure="0.92"/>
    <point x="48.95" y="59.56" pressure="0.88"/>
    <point x="51.84" y="56.73" pressure="0.83"/>
    <point x="55.28" y="54.61" pressure="0.78"/>
    <point x="58.87" y="52.76" pressure="0.73"/>
  </stroke>
  <stroke id="199" atlas="0" sx="531" sy="294" w="32" h="47" x="176" y="135" layer="1" colour="#806148" size="8.08">
    <point x="182.5" y="175.5" pressure="0.74"/>
    <point x="183.56" y="171.6" pressure="0.82"/>
    <point x="185.69" y="168.17" pressure="0.9"/>
    <point x="186.93" y="164.33" pressure="0.95"/>
    <point x="188.33" y="160.54" pressure="0.99"/>
    <point x="190.24" y="156.98" pressure="1.0"/>
    <point x="192.67" y="153.75" pressure="0.99"/>
    <point x="195.67" y="151.05" pressure="0.95"/>
    <point x="198.25" y="147.93" pressure="0.9"/>
    <point x="199.78" y="144.19" pressure="0.82"/>
    <point x="202.1" y="140.88" pressure="0.74"/>
  </stroke>
  <stroke id="200" atlas="0" sx="1415" sy="420" w="25" h="8" x="136" y="232" layer="1" colour="#300A05" size="8.08">
    <point x="142.5" y="239.5" pressure="0.81"/>
    <point x="146.45" y="238.65" pressure="0.98"/>
    <point x="150.49" y="238.51" pressure="0.98"/>
    <point x="154.42" y="239.44" pressure="0.81"/>
  </stroke>
  <stroke id="201" atlas="0" sx="291" sy="294" w="27" h="48" x="258" y="178" layer="1" colour="#BB6435" size="8.08">
    <point x="278.5" y="219.5" pressure="0.74"/>
    <point x="278.48" y="215.46" pressure="0.82"/>
    <point x="278.76" y="211.43" pressure="0.9"/>
    <point x="278.8" y="207.39" pressure="0.95"/>
    <point x="277.72" y="203.5" pressure="0.99"/>
    <point x="275.7" y="200.0" pressure="1.0"/>
    <point x="272.76" y="197.23" pressure="0.99"/>
    <point x="270.78" y="193.71" pressure="0.95"/>
    <point x="268.41" y="190.43" pressure="0.9"/>
    <point x="265.7" y="187.44" pressure="0.82"/>
    <point x="263.85" y="183.84" pressure="0.74"/>
  </stroke>
  <stroke id="202" atlas="0" sx="1314" sy="294" w="35" h="44" x="262" y="128" layer="1" colour="#D06A35" size="8.08">
    <point x="268.5" y="134.5" pressure="0.74"/>
    <point x="269.23" y="138.47" pressure="0.82"/>
    <point x="270.14" y="142.41" pressure="0.9"/>
    <point x="271.39" y="146.25" pressure="0.95"/>
    <point x="273.13" y="149.9" pressure="0.99"/>
    <point x="275.4" y="153.24" pressure="1.0"/>
    <point x="278.03" y="156.31" pressure="0.99"/>
    <point x="280.67" y="159.37" pressure="0.95"/>
    <point x="283.47" y="162.28" pressure="0.9"/>
    <point x="286.83" y="164.52" pressure="0.82"/>
    <point x="290.57" y="166.06" pressure="0.74"/>
  </stroke>
  <stroke id="203" atlas="0" sx="1632" sy="346" w="47" h="33" x="102" y="154" layer="1" colour="#110101" size="8.08">
    <point x="142.5" y="160.5" pressure="0.74"/>
    <point x="139.19" y="162.81" pressure="0.82"/>
    <point x="135.68" y="164.81" pressure="0.9"/>
    <point x="131.89" y="166.22" pressure="0.95"/>
    <point x="127.88" y="166.72" pressure="0.99"/>
    <point x="124.13" y="168.21" pressure="1.0"/>
    <point x="120.53" y="170.04" pressure="0.99"/>
    <point x="117.23" y="172.37" pressure="0.95"/>
    <point x="114.16" y="175.01" pressure="0.9"/>
    <point x="111.25" y="177.81" pressure="0.82"/>
    <point x="108.47" y="180.74" pressure="0.74"/>
  </stroke>
  <stroke id="204" atlas="0" sx="1086" sy="420" w="8" h="13" x="312" y="206" layer="1" colour="#BA5E2C" size="8.08">
    <point x="318.5" y="212.5" pressure="1.0"/>
  </stroke>
  <stroke id="205" atlas="0" sx="539" sy="388" w="14" h="30" x="22" y="131" layer="2" colour="#70321B" size="4.04">
    <point x="26.5" y="156.5" pressure="0.74"/>
    <point x="26.68" y="154.49" pressure="0.81"/>
    <point x="26.83" y="152.47" pressure="0.88"/>
    <point x="27.07" y="150.47" pressure="0.94"/>
    <point x="27.41" y="148.48" pressure="0.98"/>
    <point x="27.34" y="146.46" pressure="1.0"/>
    <point x="27.84" y="144.5" pressure="1.0"/>
    <point x="28.58" y="142.62" pressure="0.98"/>
    <point x="29.8" y="141.01" pressure="0.94"/>
    <point x="30.72" y="139.21" pressure="0.88"/>
    <point x="31.45" y="137.33" pressure="0.81"/>
    <point x="31.93" y="135.36" pressure="0.74"/>
  </stroke>
  <stroke id="206" atlas="0" sx="1046" sy="346" w="22" h="37" x="97" y="45" layer="2" colour="#B17D4C" size="4.04">
    <point x="113.5" y="49.5" pressure="0.73"/>
    <point x="113.5" y="51.52" pressure="0.78"/>
    <point x="114.1" y="53.45" pressure="0.83"/>
    <point x="114.14" y="55.47" pressure="0.88"/>
    <point x="113.86" y="57.47" pressure="0.92"/>
    <point x="113.42" y="59.44" pressure="0.96"/>
    <point x="112.82" y="61.37" pressure="0.98"/>
    <point x="111.97" y="63.2" pressure="0.99"/>
    <point x="110.9" y="64.91" pressure="1.0"/>
    <point x="109.66" y="66.51" pressure="0.99"/>
    <point x="108.35" y="68.05" pressure="0.98"/>
    <point x="107.0" y="69.55" pressure="0.96"/>
    <point x="105.71" y="71.11" pressure="0.92"/>
    <point x="104.46" y="72.69" pressure="0.88"/>
    <point x="103.26" y="74.32" pressure="0.83"/>
    <point x="102.15" y="76.0" pressure="0.78"/>
    <point x="101.11" y="77.74" pressure="0.73"/>
  </stroke>
  <stroke id="207" atlas="0" sx="708" sy="420" w="22" h="16" x="120" y="224" layer="2" colour="#050100" size="4.04">
    <point x="124.5" y="239.5" pressure="0.74"/>
    <point x="124.3" y="237.49" pressure="0.82"/>
    <point x="124.5" y="235.48" pressure="0.9"/>
    <point x="125.28" y="233.62" pressure="0.95"/>
    <point x="126.58" y="232.07" pressure="0.99"/>
    <point x="128.2" y="230.87" pressure="1.0"/>
    <point x="130.03" y="230.01" pressure="0.99"/>
    <point x="131.96" y="229.43" pressure="0.95"/>
    <point x="133.95" y="229.05" pressure="0.9"/>
    <point x="135.96" y="228.83" pressure="0.82"/>
    <point x="137.98" y="228.77" pressure="0.74"/>
  </stroke>
  <stroke id="208" atlas="0" sx="1255" sy="420" w="28" h="10" x="134" y="230" layer="2" colour="#250702" size="4.04">
    <point x="138.5" y="238.5" pressure="0.74"/>
    <point x="140.07" y="237.23" pressure="0.82"/>
    <point x="141.85" y="236.28" pressure="0.9"/>
    <point x="143.73" y="235.53" pressure="0.95"/>
    <point x="145.68" y="234.99" pressure="0.99"/>
    <point x="147.66" y="234.59" pressure="1.0"/>
    <point x="149.66" y="234.31" pressure="0.99"/>
    <point x="151.67" y="234.14" pressure="0.95"/>
    <point x="153.69" y="234.04" pressure="0.9"/>
    <point x="155.7" y="233.94" pressure="0.82"/>
    <point x="157.72" y="233.83" pressure="0.74"/>
  </stroke>
  <stroke id="209" atlas="0" sx="525" sy="346" w="15" h="40" x="271" y="100" layer="2" colour="#9D5F35" size="4.04">
    <point x="276.5" y="104.5" pressure="0.73"/>
    <point x="276.04" y="106.47" pressure="0.78"/>
    <point x="275.8" y="108.47" pressure="0.83"/>
    <point x="276.18" y="110.46" pressure="0.88"/>
    <point x="275.92" y="112.46" pressure="0.92"/>
    <point x="276.29" y="114.45" pressure="0.96"/>
    <point x="276.9" y="116.37" pressure="0.98"/>
    <point x="277.76" y="118.2" pressure="0.99"/>
    <point x="278.42" y="120.11" pressure="1.0"/>
    <point x="278.9" y="122.07" pressure="0.99"/>
    <point x="279.07" y="124.08" pressure="0.98"/>
    <point x="278.83" y="126.09" pressure="0.96"/>
    <point x="278.95" y="128.11" pressure="0.92"/>
    <point x="279.5" y="130.05" pressure="0.88"/>
    <point x="280.33" y="131.89" pressure="0.83"/>
    <point x="281.24" y="133.7" pressure="0.78"/>
    <point x="281.79" y="135.64" pressure="0.73"/>
  </stroke>
  <stroke id="210" atlas="0" sx="154" sy="420" w="37" h="19" x="122" y="187" layer="2" colour="#0D0101" size="4.04">
    <point x="126.5" y="201.5" pressure="0.73"/>
    <point x="127.44" y="199.71" pressure="0.78"/>
    <point x="128.24" y="197.86" pressure="0.83"/>
    <point x="129.44" y="196.24" pressure="0.88"/>
    <point x="130.92" y="194.86" pressure="0.92"/>
    <point x="132.7" y="193.9" pressure="0.96"/>
    <point x="134.6" y="193.23" pressure="0.98"/>
    <point x="136.59" y="192.85" pressure="0.99"/>
    <point x="138.6" y="192.62" pressure="1.0"/>
    <point x="140.61" y="192.51" pressure="0.99"/>
    <point x="142.63" y="192.36" pressure="0.98"/>
    <point x="144.62" y="192.04" pressure="0.96"/>
    <point x="146.6" y="191.63" pressure="0.92"/>
    <point x="148.6" y="191.34" pressure="0.88"/>
    <point x="150.62" y="191.25" pressure="0.83"/>
    <point x="152.64" y="191.33" pressure="0.78"/>
    <point x="154.65" y="191.43" pressure="0.73"/>
  </stroke>
  <stroke id="211" atlas="0" sx="1367" sy="420" w="5" h="9" x="315" y="142" layer="2" colour="#C06233" size="4.04">
    <point x="319.5" y="146.5" pressure="1.0"/>
  </stroke>
  <stroke id="212" atlas="0" sx="1165" sy="388" w="17" h="27" x="212" y="164" layer="2" colour="#431311" size="4.04">
    <point x="216.5" y="186.5" pressure="0.74"/>
    <point x="218.06" y="185.22" pressure="0.82"/>
    <point x="219.32" y="183.64" pressure="0.9"/>
    <point x="220.08" y="181.77" pressure="0.95"/>
    <point x="220.25" y="179.75" pressure="0.99"/>
    <point x="220.95" y="177.86" pressure="1.0"/>
    <point x="221.5" y="175.92" pressure="0.99"/>
    <point x="222.35" y="174.09" pressure="0.95"/>
    <point x="223.3" y="172.3" pressure="0.9"/>
    <point x="223.98" y="170.4" pressure="0.82"/>
    <point x="224.49" y="168.44" pressure="0.74"/>
  </stroke>
  <stroke id="213" atlas="0" sx="1441" sy="420" w="14" h="8" x="281" y="0" layer="2" colour="#C37C4E" size="4.04">
    <point x="290.5" y="3.5" pressure="0.81"/>
    <point x="288.79" y="2.43" pressure="0.98"/>
    <point x="287.0" y="1.48" pressure="0.98"/>
    <point x="285.37" y="0.29" pressure="0.81"/>
  </stroke>
  <stroke id="214" atlas="0" sx="1777" sy="388" w="25" h="23" x="18" y="195" layer="2" colour="#E4B085" size="4.04">
    <point x="22.5" y="199.5" pressure="0.74"/>
    <point x="22.45" y="201.52" pressure="0.81"/>
    <point x="23.04" y="203.45" pressure="0.87"/>
    <point x="23.88" y="205.29" pressure="0.92"/>
    <point x="25.24" y="206.78" pressure="0.97"/>
    <point x="26.19" y="208.56" pressure="0.99"/>
    <point x="27.66" y="209.95" pressure="1.0"/>
    <point x="29.46" y="210.86" pressure="0.99"/>
    <point x="31.42" y="211.35" pressure="0.97"/>
    <point x="33.44" y="211.45" pressure="0.92"/>
    <point x="35.45" y="211.69" pressure="0.87"/>
    <point x="37.39" y="212.23" pressure="0.81"/>
    <point x="39.13" y="213.27" pressure="0.74"/>
  </stroke>
  <stroke id="215" atlas="0" sx="1664" sy="388" w="32" h="24" x="85" y="13" layer="2" colour="#B75C2F" size="4.04">
    <point x="112.5" y="17.5" pressure="0.73"/>
    <point x="110.72" y="18.45" pressure="0.79"/>
    <point x="108.95" y="19.44" pressure="0.85"/>
    <point x="107.17" y="20.38" pressure="0.9"/>
    <point x="105.37" y="21.3" pressure="0.94"/>
    <point x="103.61" y="22.29" pressure="0.97"/>
    <point x="101.84" y="23.27" pressure="0.99"/>
    <point x="100.09" y="24.27" pressure="1.0"/>
    <point x="98.38" y="25.34" pressure="0.99"/>
    <point x="96.73" y="26.51" pressure="0.97"/>
    <point x="95.31" y="27.94" pressure="0.94"/>
    <point x="93.74" y="29.22" pressure="0.9"/>
    <point x="92.15" y="30.46" pressure="0.85"/>
    <point x="90.58" y="31.73" pressure="0.79"/>
    <point x="89.01" y="33.01" pressure="0.73"/>
  </stroke>
  <stroke id="216" atlas="0" sx="105" sy="420" w="27" h="20" x="276" y="69" layer="2" colour="#D48550" size="4.04">
    <point x="298.5" y="84.5" pressure="0.74"/>
    <point x="297.36" y="82.84" pressure="0.81"/>
    <point x="295.97" y="81.37" pressure="0.88"/>
    <point x="294.63" y="79.86" pressure="0.94"/>
    <point x="293.18" y="78.44" pressure="0.98"/>
    <point x="291.7" y="77.07" pressure="1.0"/>
    <point x="290.08" y="75.86" pressure="1.0"/>
    <point x="288.26" y="75.0" pressure="0.98"/>
    <point x="286.41" y="74.18" pressure="0.94"/>
    <point x="284.43" y="73.79" pressure="0.88"/>
    <point x="282.44" y="73.42" pressure="0.81"/>
    <point x="280.43" y="73.55" pressure="0.74"/>
  </stroke>
  <stroke id="217" atlas="0" sx="1183" sy="388" w="15" h="27" x="22" y="182" layer="2" colour="#DA9D6B" size="4.04">
    <point x="26.5" y="204.5" pressure="0.74"/>
    <point x="27.67" y="202.85" pressure="0.82"/>
    <point x="28.74" y="201.14" pressure="0.9"/>
    <point x="29.83" y="199.44" pressure="0.95"/>
    <point x="30.67" y="197.6" pressure="0.99"/>
    <point x="31.56" y="195.79" pressure="1.0"/>
    <point x="32.15" y="193.86" pressure="0.99"/>
    <point x="32.41" y="191.85" pressure="0.95"/>
    <point x="32.36" y="189.83" pressure="0.9"/>
    <point x="32.1" y="187.83" pressure="0.82"/>
    <point x="31.67" y="185.86" pressure="0.74"/>
  </stroke>
  <stroke id="218" atlas="0" sx="1567" sy="420" w="11" h="5" x="14" y="0" layer="2" colour="#1F160C" size="4.04">
    <point x="18.5" y="0.5" pressure="0.91"/>
    <point x="20.46" y="0.02" pressure="0.91"/>
  </stroke>
  <stroke id="219" atlas="0" sx="397" sy="420" w="27" h="18" x="93" y="10" layer="2" colour="#AB5028" size="4.04">
    <point x="115.5" y="14.5" pressure="0.74"/>
    <point x="113.72" y="15.46" pressure="0.82"/>
    <point x="111.94" y="16.42" pressure="0.9"/>
    <point x="110.14" y="17.32" pressure="0.95"/>
    <point x="108.34" y="18.25" pressure="0.99"/>
    <point x="106.55" y="19.18" pressure="1.0"/>
    <point x="104.77" y="20.13" pressure="0.99"/>
    <point x="103.01" y="21.13" pressure="0.95"/>
    <point x="101.27" y="22.14" pressure="0.9"/>
    <point x="99.5" y="23.12" pressure="0.82"/>
    <point x="97.74" y="24.11" pressure="0.74"/>
  </stroke>
  <stroke id="220" atlas="0" sx="967" sy="420" w="29" h="13" x="170" y="222" layer="2" colour="#88240F" size="4.04">
    <point x="174.5" y="230.5" pressure="0.74"/>
    <point x="176.49" y="230.16" pressure="0.82"/>
    <point x="178.48" y="229.83" pressure="0.9"/>
    <point x="180.47" y="229.47" pressure="0.95"/>
    <point x="182.46" y="229.11" pressure="0.99"/>
    <point x="184.44" y="228.72" pressure="1.0"/>
    <point x="186.42" y="228.31" pressure="0.99"/>
    <point x="188.39" y="227.89" pressure="0.95"/>
    <point x="190.36" y="227.44" pressure="0.9"/>
    <point x="192.33" y="226.96" pressure="0.82"/>
    <point x="194.28" y="226.46" pressure="0.74"/>
  </stroke>
  <stroke id="221" atlas="0" sx="1373" sy="420" w="5" h="9" x="0" y="109" layer="2" colour="#A7673D" size="4.04">
    <point x="0.5" y="113.5" pressure="1.0"/>
  </stroke>
  <stroke id="222" atlas="0" sx="55" sy="420" w="21" h="21" x="0" y="93" layer="2" colour="#DA8651" size="4.04">
    <point x="0.5" y="109.5" pressure="0.74"/>
    <point x="2.13" y="108.3" pressure="0.82"/>
    <point x="3.62" y="106.94" pressure="0.9"/>
    <point x="5.02" y="105.49" pressure="0.95"/>
    <point x="6.49" y="104.1" pressure="0.99"/>
    <point x="8.06" y="102.83" pressure="1.0"/>
    <point x="9.65" y="101.58" pressure="0.99"/>
    <point x="11.45" y="100.67" pressure="0.95"/>
    <point x="13.12" y="99.53" pressure="0.9"/>
    <point x="14.55" y="98.11" pressure="0.82"/>
    <point x="16.35" y="97.18" pressure="0.74"/>
  </stroke>
  <stroke id="223" atlas="0" sx="1199" sy="388" w="15" h="27" x="277" y="100" layer="2" colour="#B56132" size="4.04">
    <point x="282.5" y="122.5" pressure="0.74"/>
    <point x="282.54" y="120.48" pressure="0.82"/>
    <point x="282.51" y="118.46" pressure="0.9"/>
    <point x="282.33" y="116.45" pressure="0.95"/>
    <point x="281.99" y="114.46" pressure="0.99"/>
    <point x="282.03" y="112.44" pressure="1.0"/>
    <point x="282.42" y="110.46" pressure="0.99"/>
    <point x="283.12" y="108.56" pressure="0.95"/>
    <point x="284.25" y="106.89" pressure="0.9"/>
    <point x="285.67" y="105.44" pressure="0.82"/>
    <point x="287.31" y="104.27" pressure="0.74"/>
  </stroke>
  <stroke id="224" atlas="0" sx="896" sy="420" w="38" h="13" x="81" y="227" layer="2" colour="#230C04" size="4.04">
    <point x="114.5" y="239.5" pressure="0.73"/>
    <point x="113.52" y="237.73" pressure="0.78"/>
    <point x="112.21" y="236.2" pressure="0.83"/>
    <point x="110.6" y="234.98" pressure="0.88"/>
    <point x="108.76" y="234.14" pressure="0.92"/>
    <point x="106.76" y="233.91" pressure="0.96"/>
    <point x="104.76" y="234.2" pressure="0.98"/>
    <point x="102.74" y="234.38" pressure="0.99"/>
    <point x="100.72" y="234.41" pressure="1.0"/>
    <point x="98.71" y="234.27" pressure="0.99"/>
    <point x="96.69" y="234.15" pressure="0.98"/>
    <point x="94.77" y="233.52" pressure="0.96"/>
    <point x="92.87" y="232.85" pressure="0.92"/>
    <point x="90.9" y="232.42" pressure="0.88"/>
    <point x="88.9" y="232.12" pressure="0.83"/>
    <point x="86.9" y="231.79" pressure="0.78"/>
    <point x="85.01" y="231.09" pressure="0.73"/>
  </stroke>
  <stroke id="225" atlas="0" sx="1964" sy="388" w="26" h="22" x="47" y="218" layer="2" colour="#713B21" size="4.04">
    <point x="68.5" y="238.5" pressure="0.74"/>
    <point x="66.89" y="237.28" pressure="0.81"/>
    <point x="65.32" y="236.01" pressure="0.87"/>
    <point x="63.8" y="234.68" pressure="0.92"/>
    <point x="62.35" y="233.28" pressure="0.97"/>
    <point x="60.91" y="231.86" pressure="0.99"/>
    <point x="59.47" y="230.43" pressure="1.0"/>
    <point x="58.09" y="228.96" pressure="0.99"/>
    <point x="56.69" y="227.5" pressure="0.97"/>
    <point x="55.22" y="226.12" pressure="0.92"/>
    <point x="53.66" y="224.84" pressure="0.87"/>
    <point x="52.18" y="223.47" pressure="0.81"/>
    <point x="50.78" y="222.01" pressure="0.74"/>
  </stroke>
  <stroke id="226" atlas="0" sx="546" sy="420" w="39" h="16" x="65" y="224" layer="2" colour="#0B0201" size="4.04">
    <point x="99.5" y="236.5" pressure="0.73"/>
    <point x="97.54" y="236.02" pressure="0.78"/>
    <point x="95.53" y="235.84" pressure="0.83"/>
    <point x="93.54" y="235.45" pressure="0.88"/>
    <point x="91.53" y="235.64" pressure="0.92"/>
    <point x="89.52" y="235.46" pressure="0.96"/>
    <point x="87.51" y="235.34" pressure="0.98"/>
    <point x="85.49" y="235.22" pressure="0.99"/>
    <point x="83.47" y="235.06" pressure="1.0"/>
    <point x="81.49" y="234.69" pressure="0.99"/>
    <point x="79.7" y="233.75" pressure="0.98"/>
    <point x="78.04" y="232.6" pressure="0.96"/>
    <point x="76.27" y="231.63" pressure="0.92"/>
    <point x="74.41" y="230.83" pressure="0.88"/>
    <point x="72.61" y="229.92" pressure="0.83"/>
    <point x="70.87" y="228.9" pressure="0.78"/>
    <point x="69.05" y="228.02" pressure="0.73"/>
  </stroke>
  <stroke id="227" atlas="0" sx="554" sy="388" w="12" h="30" x="30" y="0" layer="2" colour="#150F08" size="4.04">
    <point x="37.5" y="0.5" pressure="0.73"/>
    <point x="36.54" y="2.28" pressure="0.8"/>
    <point x="36.17" y="4.27" pressure="0.86"/>
    <point x="36.14" y="6.29" pressure="0.91"/>
    <point x="35.69" y="8.25" pressure="0.95"/>
    <point x="35.63" y="10.27" pressure="0.98"/>
    <point x="35.87" y="12.28" pressure="1.0"/>
    <point x="36.15" y="14.28" pressure="1.0"/>
    <point x="36.24" y="16.3" pressure="0.98"/>
    <point x="36.07" y="18.31" pressure="0.95"/>
    <point x="35.82" y="20.31" pressure="0.91"/>
    <point x="35.34" y="22.27" pressure="0.86"/>
    <point x="34.86" y="24.24" pressure="0.8"/>
    <point x="34.18" y="26.14" pressure="0.73"/>
  </stroke>
  <stroke id="228" atlas="0" sx="785" sy="346" w="13" h="38" x="91" y="113" layer="2" colour="#130300" size="4.04">
    <point x="98.5" y="146.5" pressure="0.73"/>
    <point x="98.37" y="144.48" pressure="0.79"/>
    <point x="98.22" y="142.47" pressure="0.84"/>
    <point x="98.16" y="140.45" pressure="0.89"/>
    <point x="98.36" y="138.44" pressure="0.93"/>
    <point x="98.74" y="136.46" pressure="0.96"/>
    <point x="99.46" y="134.57" pressure="0.99"/>
    <point x="99.67" y="132.56" pressure="1.0"/>
    <point x="99.48" y="130.55" pressure="1.0"/>
    <point x="99.22" y="128.54" pressure="0.99"/>
    <point x="98.66" y="126.6" pressure="0.96"/>
    <point x="97.92" y="124.73" pressure="0.93"/>
    <point x="97.09" y="122.88" pressure="0.89"/>
    <point x="96.36" y="121.0" pressure="0.84"/>
    <point x="95.6" y="119.13" pressure="0.79"/>
    <point x="94.88" y="117.24" pressure="0.73"/>
  </stroke>
  <stroke id="229" atlas="0" sx="935" sy="420" w="31" h="13" x="166" y="226" layer="2" colour="#300704" size="4.04">
    <point x="170.5" y="234.5" pressure="0.74"/>
    <point x="172.5" y="234.22" pressure="0.81"/>
    <point x="174.5" y="233.91" pressure="0.88"/>
    <point x="176.49" y="233.6" pressure="0.94"/>
    <point x="178.49" y="233.29" pressure="0.98"/>
    <point x="180.49" y="232.98" pressure="1.0"/>
    <point x="182.48" y="232.64" pressure="1.0"/>
    <point x="184.46" y="232.26" pressure="0.98"/>
    <point x="186.45" y="231.89" pressure="0.94"/>
    <point x="188.42" y="231.47" pressure="0.88"/>
    <point x="190.39" y="231.04" pressure="0.81"/>
    <point x="192.36" y="230.59" pressure="0.74"/>
  </stroke>
  <stroke id="230" atlas="0" sx="1331" sy="388" w="19" h="26" x="291" y="61" layer="2" colour="#D58451" size="4.04">
    <point x="305.5" y="65.5" pressure="0.74"/>
    <point x="304.02" y="66.88" pressure="0.82"/>
    <point x="302.6" y="68.31" pressure="0.9"/>
    <point x="301.62" y="70.08" pressure="0.95"/>
    <point x="300.48" y="71.74" pressure="0.99"/>
    <point x="299.13" y="73.25" pressure="1.0"/>
    <point x="298.31" y="75.09" pressure="0.99"/>
    <point x="297.4" y="76.9" pressure="0.95"/>
    <point x="296.46" y="78.69" pressure="0.9"/>
    <point x="295.47" y="80.44" pressure="0.82"/>
    <point x="295.01" y="82.41" pressure="0.74"/>
  </stroke>
  <stroke id="231" atlas="0" sx="656" sy="420" w="26" h="16" x="173" y="175" layer="2" colour="#C1AE9D" size="4.04">
    <point x="194.5" y="179.5" pressure="0.74"/>
    <point x="192.48" y="179.41" pressure="0.82"/>
    <point x="190.46" y="179.45" pressure="0.9"/>
    <point x="188.45" y="179.6" pressure="0.95"/>
    <point x="186.46" y="179.95" pressure="0.99"/>
    <point x="184.6" y="180.75" pressure="1.0"/>
    <point x="182.85" y="181.76" pressure="0.99"/>
    <point x="181.06" y="182.69" pressure="0.95"/>
    <point x="179.42" y="183.88" pressure="0.9"/>
    <point x="178.11" y="185.41" pressure="0.82"/>
    <point x="177.19" y="187.21" pressure="0.74"/>
  </stroke>
  <stroke id="232" atlas="0" sx="192" sy="420" w="26" h="19" x="93" y="12" layer="2" colour="#964B28" size="4.04">
    <point x="114.5" y="16.5" pressure="0.74"/>
    <point x="112.74" y="17.49" pressure="0.82"/>
    <point x="110.97" y="18.47" pressure="0.9"/>
    <point x="109.22" y="19.48" pressure="0.95"/>
    <point x="107.46" y="20.47" pressure="0.99"/>
    <point x="105.68" y="21.42" pressure="1.0"/>
    <point x="103.93" y="22.43" pressure="0.99"/>
    <point x="102.17" y="23.43" pressure="0.95"/>
    <point x="100.41" y="24.41" pressure="0.9"/>
    <point x="98.69" y="25.47" pressure="0.82"/>
    <point x="97.04" y="26.63" pressure="0.74"/>
  </stroke>
  <stroke id="233" atlas="0" sx="1379" sy="420" w="5" h="9" x="315" y="145" layer="2" colour="#AA562A" size="4.04">
    <point x="319.5" y="149.5" pressure="1.0"/>
  </stroke>
  <stroke id="234" atlas="0" sx="1544" sy="420" w="11" h="6" x="104" y="234" layer="2" colour="#280C03" size="4.04">
    <point x="110.5" y="238.5" pressure="0.91"/>
    <point x="108.68" y="239.38" pressure="0.91"/>
  </stroke>
  <stroke id="235" atlas="0" sx="846" sy="420" w="25" h="14" x="143" y="226" layer="2" colour="#330B09" size="4.04">
    <point x="163.5" y="239.5" pressure="0.74"/>
    <point x="162.89" y="237.58" pressure="0.82"/>
    <point x="162.01" y="235.76" pressure="0.9"/>
    <point x="160.65" y="234.26" pressure="0.95"/>
    <point x="159.0" y="233.09" pressure="0.99"/>
    <point x="157.19" y="232.2" pressure="1.0"/>
    <point x="155.28" y="231.53" pressure="0.99"/>
    <point x="153.32" y="231.05" pressure="0.95"/>
    <point x="151.33" y="230.7" pressure="0.9"/>
    <point x="149.33" y="230.45" pressure="0.82"/>
    <point x="147.32" y="230.26" pressure="0.74"/>
  </stroke>
  <stroke id="236" atlas="0" sx="1385" sy="420" w="5" h="9" x="315" y="74" layer="2" colour="#DEA06F" size="4.04">
    <point x="319.5" y="78.5" pressure="1.0"/>
  </stroke>
  <stroke id="237" atlas="0" sx="1195" sy="420" w="29" h="10" x="144" y="53" layer="2" colour="#BD5F21" size="4.04">
    <point x="148.5" y="57.5" pressure="0.74"/>
    <point x="150.52" y="57.48" pressure="0.82"/>
    <point x="152.54" y="57.46" pressure="0.9"/>
    <point x="154.56" y="57.45" pressure="0.95"/>
    <point x="156.58" y="57.48" pressure="0.99"/>
    <point x="158.6" y="57.54" pressure="1.0"/>
    <point x="160.61" y="57.67" pressure="0.99"/>
    <point x="162.62" y="57.88" pressure="0.95"/>
    <point x="164.63" y="58.09" pressure="0.9"/>
    <point x="166.64" y="58.33" pressure="0.82"/>
    <point x="168.63" y="58.66" pressure="0.74"/>
  </stroke>
  <stroke id="238" atlas="0" sx="443" sy="388" w="32" h="30" x="215" y="20" layer="2" colour="#9E4E21" size="4.04">
    <point x="242.5" y="24.5" pressure="0.73"/>
    <point x="240.74" y="25.49" pressure="0.78"/>
    <point x="238.77" y="25.91" pressure="0.83"/>
    <point x="237.0" y="26.89" pressure="0.88"/>
    <point x="235.34" y="28.05" pressure="0.92"/>
    <point x="234.0" y="29.56" pressure="0.96"/>
    <point x="232.52" y="30.93" pressure="0.98"/>
    <point x="231.28" y="32.53" pressure="0.99"/>
    <point x="230.34" y="34.32" pressure="1.0"/>
    <point x="229.4" y="36.1" pressure="0.99"/>
    <point x="228.49" y="37.9" pressure="0.98"/>
    <point x="227.44" y="39.63" pressure="0.96"/>
    <point x="226.0" y="41.05" pressure="0.92"/>
    <point x="224.45" y="42.34" pressure="0.88"/>
    <point x="222.95" y="43.69" pressure="0.83"/>
    <point x="221.38" y="44.97" pressure="0.78"/>
    <point x="219.69" y="46.07" pressure="0.73"/>
  </stroke>
  <stroke id="239" atlas="0" sx="1301" sy="420" w="29" h="9" x="119" y="160" layer="2" colour="#300502" size="4.04">
    <point x="143.5" y="164.5" pressure="0.74"/>
    <point x="141.51" y="164.15" pressure="0.82"/>
    <point x="139.49" y="164.15" pressure="0.9"/>
    <point x="137.5" y="164.51" pressure="0.95"/>
    <point x="135.51" y="164.84" pressure="0.99"/>
    <point x="133.49" y="164.85" pressure="1.0"/>
    <point x="131.47" y="164.86" pressure="0.99"/>
    <point x="129.47" y="164.6" pressure="0.95"/>
    <point x="127.48" y="164.25" pressure="0.9"/>
    <point x="125.46" y="164.24" pressure="0.82"/>
    <point x="123.46" y="164.54" pressure="0.74"/>
  </stroke>
  <stroke id="240" atlas="0" sx="1991" sy="388" w="23" h="22" x="1" y="190" layer="2" colour="#B18159" size="4.04">
    <point x="19.5" y="194.5" pressure="0.74"/>
    <point x="18.46" y="196.23" pressure="0.82"/>
    <point x="17.18" y="197.79" pressure="0.9"/>
    <point x="15.69" y="199.16" pressure="0.95"/>
    <point x="14.22" y="200.55" pressure="0.99"/>
    <point x="12.73" y="201.91" pressure="1.0"/>
    <point x="11.16" y="203.18" pressure="0.99"/>
    <point x="9.6" y="204.46" pressure="0.95"/>
    <point x="8.18" y="205.9" pressure="0.9"/>
    <point x="6.67" y="207.24" pressure="0.82"/>
    <point x="4.83" y="208.08" pressure="0.74"/>
  </stroke>
  <stroke id="241" atlas="0" sx="133" sy="420" w="20" h="20" x="234" y="0" layer="2" colour="#BD6C38" size="4.04">
    <point x="249.5" y="0.5" pressure="0.74"/>
    <point x="249.37" y="2.52" pressure="0.82"/>
    <point x="249.21" y="4.53" pressure="0.9"/>
    <point x="248.42" y="6.39" pressure="0.95"/>
    <point x="247.26" y="8.04" pressure="0.99"/>
    <point x="245.92" y="9.56" pressure="1.0"/>
    <point x="244.78" y="11.22" pressure="0.99"/>
    <point x="243.32" y="12.62" pressure="0.95"/>
    <point x="241.58" y="13.65" pressure="0.9"/>
    <point x="239.81" y="14.61" pressure="0.82"/>
    <point x="238.11" y="15.7" pressure="0.74"/>
  </stroke>
  <stroke id="242" atlas="0" sx="359" sy="420" w="37" h="18" x="95" y="222" layer="2" colour="#1A0900" size="4.04">
    <point x="127.5" y="239.5" pressure="0.73"/>
    <point x="126.68" y="237.65" pressure="0.78"/>
    <point x="125.35" y="236.13" pressure="0.83"/>
    <point x="123.71" y="234.95" pressure="0.88"/>
    <point x="121.94" y="233.99" pressure="0.92"/>
    <point x="120.07" y="233.2" pressure="0.96"/>
    <point x="118.15" y="232.59" pressure="0.98"/>
    <point x="116.21" y="232.02" pressure="0.99"/>
    <point x="114.27" y="231.45" pressure="1.0"/>
    <point x="112.35" y="230.84" pressure="0.99"/>
    <point x="110.42" y="230.23" pressure="0.98"/>
    <point x="108.51" y="229.58" pressure="0.96"/>
    <point x="106.59" y="228.95" pressure="0.92"/>
    <point x="104.67" y="228.32" pressure="0.88"/>
    <point x="102.75" y="227.7" pressure="0.83"/>
    <point x="100.85" y="227.02" pressure="0.78"/>
    <point x="98.94" y="226.35" pressure="0.73"/>
  </stroke>
  <stroke id="243" atlas="0" sx="2015" sy="388" w="18" h="22" x="259" y="0" layer="2" colour="#BB6C37" size="4.04">
    <point x="272.5" y="0.5" pressure="0.74"/>
    <point x="271.8" y="2.4" pressure="0.82"/>
    <point x="271.02" y="4.26" pressure="0.9"/>
    <point x="269.91" y="5.94" pressure="0.95"/>
    <point x="268.39" y="7.28" pressure="0.99"/>
    <point x="267.32" y="8.99" pressure="1.0"/>
    <point x="266.69" y="10.91" pressure="0.99"/>
    <point x="266.51" y="12.92" pressure="0.95"/>
    <point x="265.89" y="14.85" pressure="0.9"/>
    <point x="264.73" y="16.5" pressure="0.82"/>
    <point x="263.15" y="17.76" pressure="0.74"/>
  </stroke>
  <stroke id="244" atlas="0" sx="1579" sy="420" w="9" h="5" x="131" y="235" layer="2" colour="#0F0301" size="4.04">
    <point x="135.5" y="239.5" pressure="1.0"/>
  </stroke>
  <stroke id="245" atlas="0" sx="425" sy="420" w="26" h="17" x="162" y="0" layer="2" colour="#CE6226" size="4.04">
    <point x="183.5" y="0.5" pressure="0.74"/>
    <point x="182.82" y="2.4" pressure="0.81"/>
    <point x="181.87" y="4.18" pressure="0.88"/>
    <point x="180.43" y="5.6" pressure="0.94"/>
    <point x="178.66" y="6.58" pressure="0.98"/>
    <point x="176.84" y="7.44" pressure="1.0"/>
    <point x="175.0" y="8.28" pressure="1.0"/>
    <point x="173.2" y="9.19" pressure="0.98"/>
    <point x="171.53" y="10.34" pressure="0.94"/>
    <point x="169.75" y="11.28" pressure="0.88"/>
    <point x="167.83" y="11.93" pressure="0.81"/>
    <point x="165.85" y="12.34" pressure="0.74"/>
  </stroke>
  <stroke id="246" atlas="0" sx="1916" sy="346" w="12" h="32" x="35" y="0" layer="2" colour="#110C07" size="4.04">
    <point x="39.5" y="0.5" pressure="0.73"/>
    <point x="39.52" y="2.52" pressure="0.79"/>
    <point x="39.92" y="4.5" pressure="0.85"/>
    <point x="39.94" y="6.52" pressure="0.9"/>
    <point x="40.52" y="8.46" pressure="0.94"/>
    <point x="41.42" y="10.26" pressure="0.97"/>
    <point x="42.12" y="12.16" pressure="0.99"/>
    <point x="42.36" y="14.16" pressure="1.0"/>
    <point x="42.49" y="16.18" pressure="0.99"/>
    <point x="42.83" y="18.17" pressure="0.97"/>
    <point x="42.67" y="20.18" pressure="0.94"/>
    <point x="42.14" y="22.13" pressure="0.9"/>
    <point x="41.35" y="23.99" pressure="0.85"/>
    <point x="40.33" y="25.74" pressure="0.79"/>
    <point x="39.1" y="27.34" pressure="0.73"/>
  </stroke>
  <stroke id="247" atlas="0" sx="996" sy="388" w="14" h="28" x="91" y="122" layer="2" colour="#210402" size="4.04">
    <point x="100.5" y="145.5" pressure="0.74"/>
    <point x="100.28" y="143.49" pressure="0.82"/>
    <point x="100.13" y="141.48" pressure="0.9"/>
    <point x="100.17" y="139.46" pressure="0.95"/>
    <point x="100.4" y="137.45" pressure="0.99"/>
    <point x="100.05" y="135.46" pressure="1.0"/>
    <point x="99.38" y="133.56" pressure="0.99"/>
    <point x="98.52" y="131.73" pressure="0.95"/>
    <point x="97.55" y="129.96" pressure="0.9"/>
    <point x="96.54" y="128.21" pressure="0.82"/>
    <point x="95.48" y="126.48" pressure="0.74"/>
  </stroke>
  <stroke id="248" atlas="0" sx="1371" sy="388" w="16" h="26" x="20" y="180" layer="2" colour="#DDA679" size="4.04">
    <point x="24.5" y="201.5" pressure="0.74"/>
    <point x="25.92" y="200.06" pressure="0.82"/>
    <point x="27.29" y="198.58" pressure="0.9"/>
    <point x="28.61" y="197.05" pressure="0.95"/>
    <point x="29.78" y="195.4" pressure="0.99"/>
    <point x="30.95" y="193.76" pressure="1.0"/>
    <point x="31.66" y="191.87" pressure="0.99"/>
    <point x="31.92" y="189.86" pressure="0.95"/>
    <point x="31.89" y="187.84" pressure="0.9"/>
    <point x="31.63" y="185.84" pressure="0.82"/>
    <point x="31.26" y="183.85" pressure="0.74"/>
  </stroke>
  <stroke id="249" atlas="0" sx="1391" sy="420" w="5" h="9" x="315" y="79" layer="2" colour="#AA744B" size="4.04">
    <point x="319.5" y="83.5" pressure="1.0"/>
  </stroke>
  <stroke id="250" atlas="0" sx="1360" sy="420" w="6" h="9" x="314" y="81" layer="2" colour="#CE8A59" size="4.04">
    <point x="318.5" y="85.5" pressure="1.0"/>
  </stroke>
  <stroke id="251" atlas="0" sx="1091" sy="388" w="27" h="27" x="0" y="148" layer="2" colour="#AB6B44" size="4.04">
    <point x="1.5" y="170.5" pressure="0.73"/>
    <point x="3.46" y="169.99" pressure="0.79"/>
    <point x="5.36" y="169.33" pressure="0.85"/>
    <point x="6.97" y="168.1" pressure="0.9"/>
    <point x="8.29" y="166.57" pressure="0.94"/>
    <point x="9.82" y="165.26" pressure="0.97"/>
    <point x="11.41" y="164.01" pressure="0.99"/>
    <point x="12.58" y="162.36" pressure="1.0"/>
    <point x="14.02" y="160.95" pressure="0.99"/>
    <point x="15.5" y="159.57" pressure="0.97"/>
    <point x="16.92" y="158.14" pressure="0.94"/>
    <point x="18.33" y="156.68" pressure="0.9"/>
    <point x="20.1" y="155.72" pressure="0.85"/>
    <point x="21.61" y="154.37" pressure="0.79"/>
    <point x="22.73" y="152.7" pressure="0.73"/>
  </stroke>
  <stroke id="252" atlas="0" sx="1501" sy="420" w="23" h="6" x="94" y="234" layer="2" colour="#3A1307" size="4.04">
    <point x="112.5" y="239.5" pressure="0.76"/>
    <point x="110.66" y="238.67" pressure="0.87"/>
    <point x="108.69" y="238.24" pressure="0.95"/>
    <point x="106.67" y="238.3" pressure="0.99"/>
    <point x="104.66" y="238.51" pressure="0.99"/>
    <point x="102.65" y="238.7" pressure="0.95"/>
    <point x="100.63" y="238.87" pressure="0.87"/>
    <point x="98.7" y="239.47" pressure="0.76"/>
  </stroke>
  <stroke id="253" atlas="0" sx="1589" sy="420" w="9" h="5" x="126" y="235" layer="2" colour="#280A02" size="4.04">
    <point x="130.5" y="239.5" pressure="1.0"/>
  </stroke>
  <stroke id="254" atlas="0" sx="1119" sy="388" w="24" h="27" x="157" y="158" layer="2" colour="#0F0201" size="4.04">
    <point x="161.5" y="180.5" pressure="0.74"/>
    <point x="162.37" y="178.68" pressure="0.81"/>
    <point x="162.75" y="176.69" pressure="0.87"/>
    <point x="163.65" y="174.88" pressure="0.92"/>
    <point x="164.66" y="173.13" pressure="0.97"/>
    <point x="165.8" y="171.47" pressure="0.99"/>
    <point x="167.15" y="169.97" pressure="1.0"/>
    <point x="168.71" y="168.68" pressure="0.99"/>
    <point x="170.38" y="167.55" pressure="0.97"/>
    <point x="172.12" y="166.51" pressure="0.92"/>
    <point x="173.86" y="165.49" pressure="0.87"/>
    <point x="175.43" y="164.22" pressure="0.81"/>
    <point x="176.81" y="162.75" pressure="0.74"/>
  </stroke>
  <stroke id="255" atlas="0" sx="1153" sy="420" w="41" h="10" x="133" y="114" layer="2" colour="#FFF7E6" size="4.04">
    <point x="169.5" y="118.5" pressure="0.73"/>
    <point x="167.5" y="118.8" pressure="0.78"/>
    <point x="165.5" y="119.09" pressure="0.83"/>
    <point x="163.49" y="119.3" pressure="0.88"/>
    <point x="161.48" y="119.47" pressure="0.92"/>
    <point x="159.47" y="119.61" pressure="0.96"/>
    <point x="157.45" y="119.7" pressure="0.98"/>
    <point x="155.43" y="119.74" pressure="0.99"/>
    <point x="153.41" y="119.69" pressure="1.0"/>
    <point x="151.39" y="119.58" pressure="0.99"/>
    <point x="149.38" y="119.45" pressure="0.98"/>
    <point x="147.36" y="119.29" pressure="0.96"/>
    <point x="145.36" y="119.52" pressure="0.92"/>
    <point x="143.34" y="119.63" pressure="0.88"/>
    <point x="141.32" y="119.71" pressure="0.83"/>
    <point x="139.3" y="119.67" pressure="0.78"/>
    <point x="137.29" y="119.53" pressure="0.73"/>
  </stroke>
  <stroke id="256" atlas="0" sx="0" sy="420" w="29" h="21" x="3" y="110" layer="2" colour="#A9653B" size="4.04">
    <point x="7.5" y="114.5" pressure="0.74"/>
    <point x="9.22" y="115.56" pressure="0.81"/>
    <point x="10.55" y="117.08" pressure="0.87"/>
    <point x="11.34" y="118.94" pressure="0.92"/>
    <point x="12.55" y="120.56" pressure="0.97"/>
    <point x="14.17" y="121.76" pressure="0.99"/>
    <point x="16.04" y="122.52" pressure="1.0"/>
    <point x="18.0" y="123.02" pressure="0.99"/>
    <point x="19.74" y="124.05" pressure="0.97"/>
    <point x="21.7" y="124.55" pressure="0.92"/>
    <point x="23.71" y="124.74" pressure="0.87"/>
    <point x="25.6" y="125.44" pressure="0.81"/>
    <point x="27.25" y="126.61" pressure="0.74"/>
  </stroke>
  <stroke id="257" atlas="0" sx="1525" sy="420" w="18" h="6" x="181" y="0" layer="2" colour="#D26528" size="4.04">
    <point x="185.5" y="0.5" pressure="0.78"/>
    <point x="187.46" y="0.98" pressure="0.91"/>
    <point x="189.32" y="1.77" pressure="0.99"/>
    <point x="191.33" y="1.99" pressure="0.99"/>
    <point x="193.33" y="1.7" pressure="0.91"/>
    <point x="195.2" y="0.96" pressure="0.78"/>
  </stroke>
  <stroke id="258" atlas="0" sx="836" sy="388" w="18" h="29" x="247" y="0" layer="2" colour="#B46736" size="4.04">
    <point x="251.5" y="1.5" pressure="0.73"/>
    <point x="253.23" y="2.53" pressure="0.79"/>
    <point x="254.56" y="4.06" pressure="0.85"/>
    <point x="255.77" y="5.68" pressure="0.9"/>
    <point x="257.02" y="7.26" pressure="0.94"/>
    <point x="257.74" y="9.15" pressure="0.97"/>
    <point x="258.07" y="11.14" pressure="0.99"/>
    <point x="258.41" y="13.13" pressure="1.0"/>
    <point x="259.32" y="14.94" pressure="0.99"/>
    <point x="260.01" y="16.84" pressure="0.97"/>
    <point x="260.21" y="18.85" pressure="0.94"/>
    <point x="259.8" y="20.82" pressure="0.9"/>
    <point x="258.78" y="22.57" pressure="0.85"/>
    <point x="257.35" y="24.0" pressure="0.79"/>
    <point x="255.6" y="25.0" pressure="0.73"/>
  </stroke>
  <stroke id="259" atlas="0" sx="505" sy="420" w="40" h="16" x="169" y="221" layer="2" colour="#380A02" size="4.04">
    <point x="173.5" y="232.5" pressure="0.73"/>
    <point x="175.5" y="232.19" pressure="0.78"/>
    <point x="177.49" y="231.89" pressure="0.83"/>
    <point x="179.49" y="231.57" pressure="0.88"/>
    <point x="181.48" y="231.23" pressure="0.92"/>
    <point x="183.46" y="230.85" pressure="0.96"/>
    <point x="185.45" y="230.47" pressure="0.98"/>
    <point x="187.43" y="230.07" pressure="0.99"/>
    <point x="189.4" y="229.65" pressure="1.0"/>
    <point x="191.37" y="229.2" pressure="0.99"/>
    <point x="193.33" y="228.69" pressure="0.98"/>
    <point x="195.27" y="228.15" pressure="0.96"/>
    <point x="197.21" y="227.59" pressure="0.92"/>
    <point x="199.15" y="227.0" pressure="0.88"/>
    <point x="201.07" y="226.37" pressure="0.83"/>
    <point x="202.97" y="225.7" pressure="0.78"/>
    <point x="204.87" y="225.0" pressure="0.73"/>
  </stroke>
  <stroke id="260" atlas="0" sx="541" sy="346" w="12" h="40" x="245" y="112" layer="2" colour="#A0270E" size="4.04">
    <point x="249.5" y="116.5" pressure="0.73"/>
    <point x="249.86" y="118.49" pressure="0.78"/>
    <point x="250.3" y="120.46" pressure="0.83"/>
    <point x="250.8" y="122.42" pressure="0.88"/>
    <point x="251.27" y="124.38" pressure="0.92"/>
    <point x="251.99" y="126.27" pressure="0.96"/>
    <point x="252.28" y="128.27" pressure="0.98"/>
    <point x="252.0" y="130.27" pressure="0.99"/>
    <point x="251.29" y="132.16" pressure="1.0"/>
    <point x="251.02" y="134.16" pressure="0.99"/>
    <point x="250.82" y="136.17" pressure="0.98"/>
    <point x="250.21" y="138.1" pressure="0.96"/>
    <point x="249.47" y="139.97" pressure="0.92"/>
    <point x="249.12" y="141.97" pressure="0.88"/>
    <point x="249.37" y="143.97" pressure="0.83"/>
    <point x="249.95" y="145.91" pressure="0.78"/>
    <point x="250.98" y="147.65" pressure="0.73"/>
  </stroke>
  <stroke id="261" atlas="0" sx="1348" sy="420" w="11" h="9" x="0" y="136" layer="2" colour="#E19058" size="4.04">
    <point x="6.5" y="140.5" pressure="0.81"/>
    <point x="4.49" y="140.26" pressure="0.98"/>
    <point x="2.48" y="140.36" pressure="0.98"/>
    <point x="0.53" y="140.9" pressure="0.81"/>
  </stroke>
  <stroke id="262" atlas="0" sx="1517" sy="388" w="10" h="25" x="43" y="215" layer="2" colour="#D9B99C" size="4.04">
    <point x="47.5" y="239.5" pressure="0.74"/>
    <point x="47.82" y="237.51" pressure="0.82"/>
    <point x="48.05" y="235.5" pressure="0.9"/>
    <point x="48.29" y="233.49" pressure="0.95"/>
    <point x="48.5" y="231.48" pressure="0.99"/>
    <point x="48.55" y="229.46" pressure="1.0"/>
    <point x="48.83" y="227.46" pressure="0.99"/>
    <point x="48.59" y="225.46" pressure="0.95"/>
    <point x="48.35" y="223.45" pressure="0.9"/>
    <point x="48.03" y="221.46" pressure="0.82"/>
    <point x="47.4" y="219.54" pressure="0.74"/>
  </stroke>
  <stroke id="263" atlas="0" sx="1307" sy="388" w="23" h="26" x="295" y="190" layer="2" colour="#8C4520" size="4.04">
    <point x="299.5" y="211.5" pressure="0.74"/>
    <point x="300.88" y="210.03" pressure="0.81"/>
    <point x="302.27" y="208.56" pressure="0.88"/>
    <point x="303.67" y="207.1" pressure="0.94"/>
    <point x="305.26" y="205.86" pressure="0.98"/>
    <point x="306.49" y="204.26" pressure="1.0"/>
    <point x="307.25" y="202.39" pressure="1.0"/>
    <point x="308.4" y="200.73" pressure="0.98"/>
    <point x="309.75" y="199.22" pressure="0.94"/>
    <point x="311.12" y="197.74" pressure="0.88"/>
    <point x="312.43" y="196.2" pressure="0.81"/>
    <point x="313.59" y="194.55" pressure="0.74"/>
  </stroke>
  <stroke id="264" atlas="0" sx="1351" sy="388" w="19" h="26" x="230" y="18" layer="2" colour="#C3622C" size="4.04">
    <point x="244.5" y="22.5" pressure="0.74"/>
    <point x="243.71" y="24.36" pressure="0.82"/>
    <point x="242.78" y="26.15" pressure="0.9"/>
    <point x="241.67" y="27.84" pressure="0.95"/>
    <point x="240.26" y="29.29" pressure="0.99"/>
    <point x="239.15" y="30.97" pressure="1.0"/>
    <point x="238.28" y="32.8" pressure="0.99"/>
    <point x="237.5" y="34.66" pressure="0.95"/>
    <point x="236.51" y="36.42" pressure="0.9"/>
    <point x="235.7" y="38.27" pressure="0.82"/>
    <point x="234.36" y="39.78" pressure="0.74"/>
  </stroke>
  <stroke id="265" atlas="0" sx="672" sy="346" w="18" h="39" x="250" y="166" layer="2" colour="#3B1405" size="4.04">
    <point x="263.5" y="170.5" pressure="0.73"/>
    <point x="262.61" y="172.31" pressure="0.78"/>
    <point x="261.7" y="174.12" pressure="0.83"/>
    <point x="261.15" y="176.06" pressure="0.88"/>
    <point x="260.65" y="178.02" pressure="0.92"/>
    <point x="259.91" y="179.9" pressure="0.96"/>
    <point x="258.93" y="181.66" pressure="0.98"/>
    <point x="257.83" y="183.36" pressure="0.99"/>
    <point x="256.99" y="185.2" pressure="1.0"/>
    <point x="256.63" y="187.18" pressure="0.99"/>
    <point x="256.53" y="189.2" pressure="0.98"/>
    <point x="256.38" y="191.22" pressure="0.96"/>
    <point x="256.29" y="193.23" pressure="0.92"/>
    <point x="256.12" y="195.25" pressure="0.88"/>
    <point x="255.7" y="197.22" pressure="0.83"/>
    <point x="255.1" y="199.15" pressure="0.78"/>
    <point x="254.44" y="201.06" pressure="0.73"/>
  </stroke>
  <stroke id="266" atlas="0" sx="1129" sy="346" w="22" h="36" x="245" y="110" layer="2" colour="#BD2F11" size="4.04">
    <point x="249.5" y="114.5" pressure="0.73"/>
    <point x="251.3" y="115.42" pressure="0.78"/>
    <point x="253.04" y="116.45" pressure="0.83"/>
    <point x="254.7" y="117.6" pressure="0.88"/>
    <point x="256.15" y="119.01" pressure="0.92"/>
    <point x="257.35" y="120.63" pressure="0.96"/>
    <point x="258.3" y="122.41" pressure="0.98"/>
    <point x="259.14" y="124.25" pressure="0.99"/>
    <point x="259.85" y="126.14" pressure="1.0"/>
    <point x="260.38" y="128.09" pressure="0.99"/>
    <point x="260.85" y="130.05" pressure="0.98"/>
    <point x="261.25" y="132.03" pressure="0.96"/>
    <point x="261.58" y="134.03" pressure="0.92"/>
    <point x="261.91" y="136.02" pressure="0.88"/>
    <point x="262.16" y="138.02" pressure="0.83"/>
    <point x="262.4" y="140.03" pressure="0.78"/>
    <point x="262.56" y="142.04" pressure="0.73"/>
  </stroke>
  <stroke id="267" atlas="0" sx="776" sy="388" w="21" h="29" x="279" y="100" layer="2" colour="#B66130" size="4.04">
    <point x="283.5" y="124.5" pressure="0.74"/>
    <point x="284.61" y="122.81" pressure="0.81"/>
    <point x="285.71" y="121.12" pressure="0.87"/>
    <point x="286.9" y="119.48" pressure="0.92"/>
    <point x="288.23" y="117.96" pressure="0.97"/>
    <point x="289.03" y="116.11" pressure="0.99"/>
    <point x="289.53" y="114.15" pressure="1.0"/>
    <point x="290.17" y="112.24" pressure="0.99"/>
    <point x="291.14" y="110.47" pressure="0.97"/>
    <point x="292.57" y="109.04" pressure="0.92"/>
    <point x="294.15" y="107.78" pressure="0.87"/>
    <point x="295.43" y="106.21" pressure="0.81"/>
    <point x="296.23" y="104.36" pressure="0.74"/>
  </stroke>
  <stroke id="268" atlas="0" sx="219" sy="420" w="21" h="19" x="105" y="221" layer="2" colour="#200403" size="4.04">
    <point x="121.5" y="239.5" pressure="0.74"/>
    <point x="121.22" y="237.5" pressure="0.82"/>
    <point x="120.83" y="235.52" pressure="0.9"/>
    <point x="120.4" y="233.54" pressure="0.95"/>
    <point x="119.43" y="231.77" pressure="0.99"/>
    <point x="118.12" y="230.23" pressure="1.0"/>
    <point x="116.59" y="228.92" pressure="0.99"/>
    <point x="114.91" y="227.8" pressure="0.95"/>
    <point x="113.15" y="226.81" pressure="0.9"/>
    <point x="111.37" y="225.85" pressure="0.82"/>
    <point x="109.46" y="225.19" pressure="0.74"/>
  </stroke>
  <stroke id="269" atlas="0" sx="1225" sy="420" w="29" h="10" x="121" y="159" layer="2" colour="#480A02" size="4.04">
    <point x="145.5" y="164.5" pressure="0.74"/>
    <point x="143.52" y="164.1" pressure="0.82"/>
    <point x="141.54" y="163.72" pressure="0.9"/>
    <point x="139.52" y="163.61" pressure="0.95"/>
    <point x="137.52" y="163.87" pressure="0.99"/>
    <point x="135.51" y="163.62" pressure="1.0"/>
    <point x="133.49" y="163.61" pressure="0.99"/>
    <point x="131.47" y="163.69" pressure="0.95"/>
    <point x="129.46" y="163.55" pressure="0.9"/>
    <point x="127.45" y="163.32" pressure="0.82"/>
    <point x="125.44" y="163.17" pressure="0.74"/>
  </stroke>
  <stroke id="270" atlas="0" sx="1144" sy="388" w="20" h="27" x="289" y="63" layer="2" colour="#B97245" size="4.04">
    <point x="304.5" y="67.5" pressure="0.74"/>
    <point x="303.94" y="69.44" pressure="0.81"/>
    <point x="303.14" y="71.3" pressure="0.88"/>
    <point x="302.54" y="73.22" pressure="0.94"/>
    <point x="301.39" y="74.89" pressure="0.98"/>
    <point x="300.02" y="76.37" pressure="1.0"/>
    <point x="298.76" y="77.95" pressure="1.0"/>
    <point x="297.8" y="79.73" pressure="0.98"/>
    <point x="297.23" y="81.67" pressure="0.94"/>
    <point x="296.1" y="83.34" pressure="0.88"/>
    <point x="294.5" y="84.58" pressure="0.81"/>
    <point x="293.19" y="86.11" pressure="0.74"/>
  </stroke>
  <stroke id="271" atlas="0" sx="1451" sy="388" w="23" h="25" x="179" y="67" layer="2" colour="#994111" size="4.04">
    <point x="183.5" y="71.5" pressure="0.74"/>
    <point x="184.74" y="73.1" pressure="0.81"/>
    <point x="185.93" y="74.73" pressure="0.88"/>
    <point x="187.03" y="76.42" pressure="0.94"/>
    <point x="187.97" y="78.21" pressure="0.98"/>
    <point x="188.34" y="80.2" pressure="1.0"/>
    <point x="189.3" y="81.97" pressure="1.0"/>
    <point x="190.69" y="83.44" pressure="0.98"/>
    <point x="192.33" y="84.63" pressure="0.94"/>
    <point x="194.07" y="85.64" pressure="0.88"/>
    <point x="195.84" y="86.62" pressure="0.81"/>
    <point x="197.6" y="87.61" pressure="0.74"/>
  </stroke>
  <stroke id="272" atlas="0" sx="1925" sy="388" w="38" h="22" x="105" y="43" layer="2" colour="#C48752" size="4.04">
    <point x="109.5" y="60.5" pressure="0.73"/>
    <point x="111.39" y="59.79" pressure="0.78"/>
    <point x="113.21" y="58.91" pressure="0.83"/>
    <point x="114.87" y="57.76" pressure="0.88"/>
    <point x="116.36" y="56.4" pressure="0.92"/>
    <point x="117.92" y="55.12" pressure="0.96"/>
    <point x="119.68" y="54.12" pressure="0.98"/>
    <point x="121.48" y="53.21" pressure="0.99"/>
    <point x="123.29" y="52.3" pressure="1.0"/>
    <point x="125.1" y="51.41" pressure="0.99"/>
    <point x="126.94" y="50.57" pressure="0.98"/>
    <point x="128.82" y="49.84" pressure="0.96"/>
    <point x="130.74" y="49.2" pressure="0.92"/>
    <point x="132.65" y="48.55" pressure="0.88"/>
    <point x="134.59" y="48.0" pressure="0.83"/>
    <point x="136.55" y="47.49" pressure="0.78"/>
    <point x="138.49" y="46.94" pressure="0.73"/>
  </stroke>
  <stroke id="273" atlas="0" sx="960" sy="388" w="35" h="28" x="79" y="17" layer="2" colour="#DA9872" size="4.04">
    <point x="109.5" y="21.5" pressure="0.73"/>
    <point x="107.72" y="22.45" pressure="0.78"/>
    <point x="105.96" y="23.45" pressure="0.83"/>
    <point x="104.22" y="24.48" pressure="0.88"/>
    <point x="102.5" y="25.53" pressure="0.92"/>
    <point x="100.8" y="26.63" pressure="0.96"/>
    <point x="99.18" y="27.82" pressure="0.98"/>
    <point x="97.63" y="29.13" pressure="0.99"/>
    <point x="96.07" y="30.41" pressure="1.0"/>
    <point x="94.5" y="31.67" pressure="0.99"/>
    <point x="92.96" y="32.98" pressure="0.98"/>
    <point x="91.38" y="34.25" pressure="0.96"/>
    <point x="89.79" y="35.49" pressure="0.92"/>
    <point x="88.21" y="36.74" pressure="0.88"/>
    <point x="86.63" y="38.01" pressure="0.83"/>
    <point x="85.0" y="39.2" pressure="0.78"/>
    <point x="83.43" y="40.47" pressure="0.73"/>
  </stroke>
  <stroke id="274" atlas="0" sx="1599" sy="420" w="9" h="5" x="303" y="235" layer="2" colour="#BC6330" size="4.04">
    <point x="307.5" y="239.5" pressure="1.0"/>
  </stroke>
  <stroke id="275" atlas="0" sx="1520" sy="346" w="11" h="34" x="272" y="195" layer="2" colour="#8B4B27" size="4.04">
    <point x="277.5" y="224.5" pressure="0.73"/>
    <point x="277.37" y="222.48" pressure="0.8"/>
    <point x="276.9" y="220.52" pressure="0.86"/>
    <point x="276.62" y="218.52" pressure="0.91"/>
    <point x="276.59" y="216.5" pressure="0.95"/>
    <point x="276.7" y="214.48" pressure="0.98"/>
    <point x="277.12" y="212.51" pressure="1.0"/>
    <point x="277.38" y="210.5" pressure="1.0"/>
    <point x="277.29" y="208.48" pressure="0.98"/>
    <point x="277.12" y="206.47" pressure="0.95"/>
    <point x="277.15" y="204.45" pressure="0.91"/>
    <point x="277.55" y="202.47" pressure="0.86"/>
    <point x="278.15" y="200.55" pressure="0.8"/>
    <point x="279.24" y="198.84" pressure="0.73"/>
  </stroke>
  <stroke id="276" atlas="0" sx="1456" sy="420" w="12" h="8" x="248" y="0" layer="2" colour="#DB7B41" size="4.04">
    <point x="252.5" y="3.5" pressure="0.85"/>
    <point x="253.87" y="2.02" pressure="1.0"/>
    <point x="255.15" y="0.45" pressure="0.85"/>
  </stroke>
  <stroke id="277" atlas="0" sx="1727" sy="388" w="22" h="24" x="198" y="180" layer="2" colour="#6C2D25" size="4.04">
    <point x="215.5" y="184.5" pressure="0.74"/>
    <point x="214.39" y="186.19" pressure="0.82"/>
    <point x="213.38" y="187.94" pressure="0.9"/>
    <point x="212.42" y="189.72" pressure="0.95"/>
    <point x="211.3" y="191.39" pressure="0.99"/>
    <point x="209.97" y="192.92" pressure="1.0"/>
    <point x="208.53" y="194.34" pressure="0.99"/>
    <point x="206.9" y="195.53" pressure="0.95"/>
    <point x="205.16" y="196.55" pressure="0.9"/>
    <point x="203.68" y="197.92" pressure="0.82"/>
    <point x="202.23" y="199.33" pressure="0.74"/>
  </stroke>
  <stroke id="278" atlas="0" sx="1397" sy="420" w="5" h="9" x="0" y="168" layer="2" colour="#C7804E" size="4.04">
    <point x="0.5" y="172.5" pressure="1.0"/>
  </stroke>
  <stroke id="279" atlas="0" sx="1609" sy="420" w="9" h="5" x="3" y="0" layer="2" colour="#19100A" size="4.04">
    <point x="7.5" y="0.5" pressure="1.0"/>
  </stroke>
  <stroke id="280" atlas="0" sx="1619" sy="420" w="9" h="5" x="113" y="235" layer="2" colour="#320D02" size="4.04">
    <point x="117.5" y="239.5" pressure="1.0"/>
  </stroke>
  <stroke id="281" atlas="0" sx="1403" sy="420" w="5" h="9" x="0" y="144" layer="2" colour="#9A633F" size="4.04">
    <point x="0.5" y="148.5" pressure="1.0"/>
  </stroke>
  <stroke id="282" atlas="0" sx="1111" sy="420" w="24" h="11" x="296" y="149" layer="2" colour="#7E3919" size="4.04">
    <point x="300.5" y="154.5" pressure="0.75"/>
    <point x="302.46" y="153.99" pressure="0.84"/>
    <point x="304.47" y="153.81" pressure="0.91"/>
    <point x="306.49" y="153.77" pressure="0.97"/>
    <point x="308.48" y="154.09" pressure="1.0"/>
    <point x="310.27" y="155.02" pressure="1.0"/>
    <point x="312.27" y="155.35" pressure="0.97"/>
    <point x="314.28" y="155.23" pressure="0.91"/>
    <point x="316.29" y="155.48" pressure="0.84"/>
    <point x="318.26" y="155.9" pressure="0.75"/>
  </stroke>
  <stroke id="283" atlas="0" sx="1409" sy="420" w="5" h="9" x="315" y="92" layer="2" colour="#C9784B" size="4.04">
    <point x="319.5" y="96.5" pressure="1.0"/>
  </stroke>
  <stroke id="284" atlas="0" sx="1069" sy="346" w="20" h="37" x="231" y="125" layer="2" colour="#B03011" size="4.04">
    <point x="246.5" y="157.5" pressure="0.73"/>
    <point x="245.25" y="155.92" pressure="0.78"/>
    <point x="243.75" y="154.56" pressure="0.83"/>
    <point x="241.92" y="153.7" pressure="0.88"/>
    <point x="240.45" y="152.31" pressure="0.92"/>
    <point x="239.47" y="150.55" pressure="0.96"/>
    <point x="239.09" y="148.56" pressure="0.98"/>
    <point x="239.06" y="146.54" pressure="0.99"/>
    <point x="238.74" y="144.55" pressure="1.0"/>
    <point x="238.03" y="142.66" pressure="0.99"/>
    <point x="237.27" y="140.79" pressure="0.98"/>
    <point x="237.01" y="138.78" pressure="0.96"/>
    <point x="236.69" y="136.79" pressure="0.92"/>
    <point x="235.86" y="134.95" pressure="0.88"/>
    <point x="235.15" y="133.06" pressure="0.83"/>
    <point x="234.93" y="131.05" pressure="0.78"/>
    <point x="235.29" y="129.06" pressure="0.73"/>
  </stroke>
  <stroke id="285" atlas="0" sx="1629" sy="420" w="9" h="5" x="94" y="0" layer="2" colour="#D66B2D" size="4.04">
    <point x="98.5" y="0.5" pressure="1.0"/>
  </stroke>
  <stroke id="286" atlas="0" sx="1750" sy="388" w="26" h="23" x="87" y="20" layer="2" colour="#FFE4D1" size="4.04">
    <point x="108.5" y="24.5" pressure="0.74"/>
    <point x="106.85" y="25.66" pressure="0.81"/>
    <point x="105.2" y="26.82" pressure="0.88"/>
    <point x="103.56" y="28.0" pressure="0.94"/>
    <point x="101.94" y="29.21" pressure="0.98"/>
    <point x="100.35" y="30.46" pressure="1.0"/>
    <point x="98.79" y="31.74" pressure="1.0"/>
    <point x="97.25" y="33.05" pressure="0.98"/>
    <point x="95.76" y="34.42" pressure="0.94"/>
    <point x="94.32" y="35.83" pressure="0.88"/>
    <point x="92.92" y="37.29" pressure="0.81"/>
    <point x="91.6" y="38.82" pressure="0.74"/>
  </stroke>
  <stroke id="287" atlas="0" sx="1475" sy="388" w="20" h="25" x="6" y="193" layer="2" colour="#C99971" size="4.04">
    <point x="21.5" y="197.5" pressure="0.74"/>
    <point x="20.63" y="199.32" pressure="0.82"/>
    <point x="19.91" y="201.21" pressure="0.9"/>
    <point x="19.47" y="203.18" pressure="0.95"/>
    <point x="18.67" y="205.04" pressure="0.99"/>
    <point x="17.82" y="206.87" pressure="1.0"/>
    <point x="16.75" y="208.58" pressure="0.99"/>
    <point x="15.34" y="210.03" pressure="0.95"/>
    <point x="13.8" y="211.34" pressure="0.9"/>
    <point x="12.15" y="212.51" pressure="0.82"/>
    <point x="10.46" y="213.61" pressure="0.74"/>
  </stroke>
  <stroke id="288" atlas="0" sx="997" sy="420" w="28" h="13" x="128" y="48" layer="2" colour="#D1823F" size="4.04">
    <point x="132.5" y="56.5" pressure="0.74"/>
    <point x="134.41" y="55.85" pressure="0.82"/>
    <point x="136.35" y="55.28" pressure="0.9"/>
    <point x="138.29" y="54.72" pressure="0.95"/>
    <point x="140.24" y="54.18" pressure="0.99"/>
    <point x="142.18" y="53.62" pressure="1.0"/>
    <point x="144.15" y="53.16" pressure="0.99"/>
    <point x="146.13" y="52.79" pressure="0.95"/>
    <point x="148.13" y="52.5" pressure="0.9"/>
    <point x="150.14" y="52.34" pressure="0.82"/>
    <point x="152.16" y="52.28" pressure="0.74"/>
  </stroke>
  <stroke id="289" atlas="0" sx="1697" sy="388" w="29" h="24" x="68" y="93" layer="2" colour="#B02E11" size="4.04">
    <point x="72.5" y="97.5" pressure="0.73"/>
    <point x="74.48" y="97.89" pressure="0.8"/>
    <point x="76.28" y="98.82" pressure="0.86"/>
    <point x="78.24" y="99.28" pressure="0.91"/>
    <point x="80.0" y="100.27" pressure="0.95"/>
    <point x="81.67" y="101.41" pressure="0.98"/>
    <point x="83.6" y="102.02" pressure="1.0"/>
    <point x="85.34" y="103.03" pressure="1.0"/>
    <point x="86.88" y="104.34" pressure="0.98"/>
    <point x="88.22" y="105.86" pressure="0.95"/>
    <point x="89.38" y="107.51" pressure="0.91"/>
    <point x="90.41" y="109.24" pressure="0.86"/>
    <point x="91.36" y="111.03" pressure="0.8"/>
    <point x="92.35" y="112.79" pressure="0.73"/>
  </stroke>
  <stroke id="290" atlas="0" sx="522" sy="388" w="16" h="30" x="98" y="38" layer="2" colour="#BB7E4C" size="4.04">
    <point x="102.5" y="63.5" pressure="0.74"/>
    <point x="103.18" y="61.6" pressure="0.81"/>
    <point x="103.86" y="59.69" pressure="0.88"/>
    <point x="104.5" y="57.78" pressure="0.94"/>
    <point x="105.06" y="55.84" pressure="0.98"/>
    <point x="105.56" y="53.88" pressure="1.0"/>
    <point x="105.98" y="51.91" pressure="1.0"/>
    <point x="106.51" y="49.96" pressure="0.98"/>
    <point x="107.21" y="48.06" pressure="0.94"/>
    <point x="107.99" y="46.2" pressure="0.88"/>
    <point x="108.86" y="44.38" pressure="0.81"/>
    <point x="109.88" y="42.63" pressure="0.74"/>
  </stroke>
  <stroke id="291" atlas="0" sx="361" sy="388" w="17" h="31" x="199" y="0" layer="2" colour="#CF652D" size="4.04">
    <point x="211.5" y="26.5" pressure="0.73"/>
    <point x="211.16" y="24.51" pressure="0.8"/>
    <point x="210.3" y="22.68" pressure="0.86"/>
    <point x="209.51" y="20.82" pressure="0.91"/>
    <point x="208.57" y="19.04" pressure="0.95"/>
    <point x="207.68" y="17.22" pressure="0.98"/>
    <point x="207.0" y="15.32" pressure="1.0"/>
    <point x="206.12" y="13.5" pressure="1.0"/>
    <point x="205.85" y="11.5" pressure="0.98"/>
    <point x="204.99" y="9.67" pressure="0.95"/>
    <point x="204.52" y="7.71" pressure="0.91"/>
    <point x="203.87" y="5.79" pressure="0.86"/>
    <point x="203.41" y="3.83" pressure="0.8"/>
    <point x="203.55" y="1.81" pressure="0.73"/>
  </stroke>
  <stroke id="292" atlas="0" sx="1639" sy="420" w="9" h="5" x="208" y="235" layer="2" colour="#1B0704" size="4.04">
    <point x="212.5" y="239.5" pressure="1.0"/>
  </stroke>
  <stroke id="293" atlas="0" sx="586" sy="420" w="38" h="16" x="269" y="74" layer="2" colour="#D17D44" size="4.04">
    <point x="302.5" y="80.5" pressure="0.73"/>
    <point x="300.58" y="81.11" pressure="0.78"/>
    <point x="298.56" y="81.26" pressure="0.83"/>
    <point x="296.54" y="81.17" pressure="0.88"/>
    <point x="294.54" y="80.87" pressure="0.92"/>
    <point x="292.62" y="80.27" pressure="0.96"/>
    <point x="290.75" y="79.51" pressure="0.98"/>
    <point x="288.79" y="79.01" pressure="0.99"/>
    <point x="286.77" y="79.05" pressure="1.0"/>
    <point x="284.76" y="79.3" pressure="0.99"/>
    <point x="282.78" y="79.71" pressure="0.98"/>
    <point x="280.79" y="80.03" pressure="0.96"/>
    <point x="278.82" y="80.49" pressure="0.92"/>
    <point x="277.01" y="81.38" pressure="0.88"/>
    <point x="275.39" y="82.58" pressure="0.83"/>
    <point x="273.98" y="84.03" pressure="0.78"/>
    <point x="273.02" y="85.81" pressure="0.73"/>
  </stroke>
  <stroke id="294" atlas="0" sx="1496" sy="388" w="20" h="25" x="244" y="108" layer="2" colour="#AF2C11" size="4.04">
    <point x="248.5" y="112.5" pressure="0.74"/>
    <point x="250.09" y="113.75" pressure="0.82"/>
    <point x="251.65" y="115.03" pressure="0.9"/>
    <point x="253.19" y="116.34" pressure="0.95"/>
    <point x="254.69" y="117.69" pressure="0.99"/>
    <point x="256.0" y="119.23" pressure="1.0"/>
    <point x="257.09" y="120.93" pressure="0.99"/>
    <point x="257.95" y="122.75" pressure="0.95"/>
    <point x="258.72" y="124.63" pressure="0.9"/>
    <point x="259.35" y="126.54" pressure="0.82"/>
    <point x="259.83" y="128.51" pressure="0.74"/>
  </stroke>
  <stroke id="295" atlas="0" sx="30" sy="420" w="24" h="21" x="51" y="219" layer="2" colour="#683621" size="4.04">
    <point x="70.5" y="239.5" pressure="0.74"/>
    <point x="69.25" y="237.92" pressure="0.81"/>
    <point x="67.85" y="236.46" pressure="0.88"/>
    <point x="66.44" y="235.01" pressure="0.94"/>
    <point x="65.04" y="233.56" pressure="0.98"/>
    <point x="63.65" y="232.08" pressure="1.0"/>
    <point x="62.25" y="230.63" pressure="1.0"/>
    <point x="60.8" y="229.22" pressure="0.98"/>
    <point x="59.39" y="227.78" pressure="0.94"/>
    <point x="57.96" y="226.35" pressure="0.88"/>
    <point x="56.48" y="224.98" pressure="0.81"/>
    <point x="54.94" y="223.68" pressure="0.74"/>
  </stroke>
  <stroke id="296" atlas="0" sx="811" sy="420" w="34" h="14" x="111" y="88" layer="2" colour="#FDA13E" size="4.04">
    <point x="140.5" y="92.5" pressure="0.73"/>
    <point x="138.55" y="93.01" pressure="0.8"/>
    <point x="136.56" y="93.39" pressure="0.86"/>
    <point x="134.54" y="93.48" pressure="0.91"/>
    <point x="132.52" y="93.5" pressure="0.95"/>
    <point x="130.51" y="93.65" pressure="0.98"/>
    <point x="128.51" y="93.94" pressure="1.0"/>
    <point x="126.53" y="94.35" pressure="1.0"/>
    <point x="124.6" y="94.96" pressure="0.98"/>
    <point x="122.68" y="95.56" pressure="0.95"/>
    <point x="120.73" y="96.11" pressure="0.91"/>
    <point x="118.79" y="96.67" pressure="0.86"/>
    <point x="116.88" y="97.32" pressure="0.8"/>
    <point x="115.02" y="98.1" pressure="0.73"/>
  </stroke>
  <stroke id="297" atlas="0" sx="1026" sy="420" w="26" h="13" x="19" y="227" layer="2" colour="#FCCFA7" size="4.04">
    <point x="23.5" y="239.5" pressure="0.74"/>
    <point x="24.96" y="238.11" pressure="0.82"/>
    <point x="26.68" y="237.04" pressure="0.9"/>
    <point x="27.97" y="235.49" pressure="0.95"/>
    <point x="29.44" y="234.1" pressure="0.99"/>
    <point x="31.21" y="233.12" pressure="1.0"/>
    <point x="33.13" y="232.51" pressure="0.99"/>
    <point x="35.02" y="231.79" pressure="0.95"/>
    <point x="37.02" y="231.5" pressure="0.9"/>
    <point x="39.01" y="231.19" pressure="0.82"/>
    <point x="41.02" y="230.95" pressure="0.74"/>
  </stroke>
  <stroke id="298" atlas="0" sx="652" sy="346" w="19" h="39" x="199" y="143" layer="2" colour="#37150C" size="4.04">
    <point x="213.5" y="177.5" pressure="0.73"/>
    <point x="212.71" y="175.64" pressure="0.78"/>
    <point x="212.15" y="173.7" pressure="0.83"/>
    <point x="211.99" y="171.68" pressure="0.88"/>
    <point x="212.15" y="169.67" pressure="0.92"/>
    <point x="212.31" y="167.66" pressure="0.96"/>
    <point x="212.23" y="165.64" pressure="0.98"/>
    <point x="211.93" y="163.64" pressure="0.99"/>
    <point x="211.49" y="161.67" pressure="1.0"/>
    <point x="210.88" y="159.74" pressure="0.99"/>
    <point x="209.97" y="157.94" pressure="0.98"/>
    <point x="209.01" y="156.16" pressure="0.96"/>
    <point x="208.17" y="154.33" pressure="0.92"/>
    <point x="207.34" y="152.48" pressure="0.88"/>
    <point x="206.18" y="150.83" pressure="0.83"/>
    <point x="204.69" y="149.47" pressure="0.78"/>
    <point x="203.65" y="147.73" pressure="0.73"/>
  </stroke>
  <stroke id="299" atlas="0" sx="1556" sy="420" w="10" h="6" x="304" y="234" layer="2" colour="#C26837" size="4.04">
    <point x="309.5" y="238.5" pressure="0.91"/>
    <point x="308.12" y="239.98" pressure="0.91"/>
  </stroke>
</painting>
