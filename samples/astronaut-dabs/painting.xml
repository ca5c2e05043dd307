<?xml version="1.0" encoding="UTF-8"?>
<painting version="1" width="320" height="240" image="painting.png">
  <atlas id="0" file="strokes-0.png"/>
  <stroke id="0" atlas="0" sx="0" sy="0" w="17" h="18" x="139" y="21" layer="0" colour="#B2A56A" size="10.76">
    <point x="148.5" y="31.5" pressure="0.91"/>
    <point x="147.31" y="29.09" pressure="0.91"/>
  </stroke>
  <stroke id="1" atlas="0" sx="1322" sy="196" w="17" h="10" x="34" y="230" layer="0" colour="#FD544E" size="10.76">
    <point x="43.5" y="237.5" pressure="0.91"/>
    <point x="42.42" y="239.96" pressure="0.91"/>
  </stroke>
  <stroke id="2" atlas="0" sx="18" sy="0" w="17" h="18" x="95" y="40" layer="0" colour="#706B34" size="10.76">
    <point x="102.5" y="47.5" pressure="0.91"/>
    <point x="103.66" y="49.93" pressure="0.91"/>
  </stroke>
  <stroke id="3" atlas="0" sx="1230" sy="76" w="18" h="17" x="189" y="137" layer="0" colour="#E6DAD4" size="10.76">
    <point x="196.5" y="144.5" pressure="0.91"/>
    <point x="198.59" y="146.19" pressure="0.91"/>
  </stroke>
  <stroke id="4" atlas="0" sx="36" sy="0" w="17" h="18" x="133" y="31" layer="0" colour="#BEB770" size="10.76">
    <point x="140.5" y="38.5" pressure="0.91"/>
    <point x="141.53" y="40.99" pressure="0.91"/>
  </stroke>
  <stroke id="5" atlas="0" sx="1447" sy="196" w="17" h="9" x="280" y="0" layer="0" colour="#A89894" size="10.76">
    <point x="289.5" y="1.5" pressure="0.91"/>
    <point x="287.81" y="0.0" pressure="0.91"/>
  </stroke>
  <stroke id="6" atlas="0" sx="1458" sy="19" w="16" h="18" x="203" y="127" layer="0" colour="#C3C1C5" size="10.76">
    <point x="210.5" y="137.5" pressure="0.91"/>
    <point x="211.22" y="134.91" pressure="0.91"/>
  </stroke>
  <stroke id="7" atlas="0" sx="1475" sy="19" w="16" h="18" x="129" y="206" layer="0" colour="#AF6A32" size="10.76">
    <point x="136.5" y="216.5" pressure="0.91"/>
    <point x="136.54" y="213.81" pressure="0.91"/>
  </stroke>
  <stroke id="8" atlas="0" sx="1576" sy="196" w="16" h="8" x="105" y="232" layer="0" colour="#806A9B" size="10.76">
    <point x="112.5" y="239.5" pressure="0.91"/>
    <point x="113.48" y="239.99" pressure="0.91"/>
  </stroke>
  <stroke id="9" atlas="0" sx="1492" sy="19" w="16" h="18" x="28" y="67" layer="0" colour="#D1BABA" size="10.76">
    <point x="35.5" y="74.5" pressure="0.91"/>
    <point x="36.32" y="77.06" pressure="0.91"/>
  </stroke>
  <stroke id="10" atlas="0" sx="260" sy="131" w="18" h="16" x="9" y="68" layer="0" colour="#340A27" size="10.76">
    <point x="19.5" y="76.5" pressure="0.91"/>
    <point x="16.96" y="75.61" pressure="0.91"/>
  </stroke>
  <stroke id="11" atlas="0" sx="1249" sy="76" w="18" h="17" x="109" y="165" layer="0" colour="#512123" size="10.76">
    <point x="119.5" y="174.5" pressure="0.91"/>
    <point x="117.17" y="173.16" pressure="0.91"/>
  </stroke>
  <stroke id="12" atlas="0" sx="1509" sy="19" w="16" h="18" x="219" y="0" layer="0" colour="#BFB4B3" size="10.76">
    <point x="227.5" y="10.5" pressure="0.91"/>
    <point x="226.81" y="7.9" pressure="0.91"/>
  </stroke>
  <stroke id="13" atlas="0" sx="1526" sy="19" w="16" h="18" x="152" y="14" layer="0" colour="#8E844C" size="10.76">
    <point x="160.5" y="24.5" pressure="0.91"/>
    <point x="160.04" y="21.85" pressure="0.91"/>
  </stroke>
  <stroke id="14" atlas="0" sx="171" sy="166" w="11" h="16" x="309" y="24" layer="0" colour="#6E6B6B" size="10.76">
    <point x="319.5" y="32.5" pressure="0.91"/>
    <point x="316.85" y="32.05" pressure="0.91"/>
  </stroke>
  <stroke id="15" atlas="0" sx="1128" sy="76" w="12" h="18" x="308" y="42" layer="0" colour="#BBBABD" size="10.76">
    <point x="315.5" y="52.5" pressure="0.91"/>
    <point x="316.1" y="49.88" pressure="0.91"/>
  </stroke>
  <stroke id="16" atlas="0" sx="1543" sy="19" w="16" h="18" x="240" y="52" layer="0" colour="#CECED3" size="10.76">
    <point x="247.5" y="62.5" pressure="0.91"/>
    <point x="248.35" y="59.95" pressure="0.91"/>
  </stroke>
  <stroke id="17" atlas="0" sx="1560" sy="19" w="16" h="18" x="0" y="29" layer="0" colour="#3C3A76" size="10.76">
    <point x="8.5" y="39.5" pressure="0.91"/>
    <point x="8.17" y="36.83" pressure="0.91"/>
  </stroke>
  <stroke id="18" atlas="0" sx="168" sy="131" w="11" h="17" x="309" y="94" layer="0" colour="#9B9592" size="10.76">
    <point x="319.5" y="103.5" pressure="0.91"/>
    <point x="317.14" y="102.21" pressure="0.91"/>
  </stroke>
  <stroke id="19" atlas="0" sx="279" sy="131" w="18" h="16" x="150" y="74" layer="0" colour="#AB8C77" size="10.76">
    <point x="157.5" y="82.5" pressure="0.91"/>
    <point x="160.09" y="81.77" pressure="0.91"/>
  </stroke>
  <stroke id="20" atlas="0" sx="54" sy="0" w="17" h="18" x="27" y="139" layer="0" colour="#9A8B7D" size="10.76">
    <point x="34.5" y="149.5" pressure="0.91"/>
    <point x="35.66" y="147.07" pressure="0.91"/>
  </stroke>
  <stroke id="21" atlas="0" sx="1577" sy="19" w="16" h="18" x="66" y="142" layer="0" colour="#F55055" size="10.76">
    <point x="74.5" y="152.5" pressure="0.91"/>
    <point x="73.7" y="149.93" pressure="0.91"/>
  </stroke>
  <stroke id="22" atlas="0" sx="72" sy="0" w="17" h="18" x="55" y="125" layer="0" colour="#B59B90" size="10.76">
    <point x="62.5" y="132.5" pressure="0.91"/>
    <point x="63.74" y="134.89" pressure="0.91"/>
  </stroke>
  <stroke id="23" atlas="0" sx="298" sy="131" w="18" h="16" x="231" y="205" layer="0" colour="#1C1B19" size="10.76">
    <point x="241.5" y="212.5" pressure="0.91"/>
    <point x="238.84" y="212.88" pressure="0.91"/>
  </stroke>
  <stroke id="24" atlas="0" sx="1594" sy="19" w="16" h="18" x="134" y="121" layer="0" colour="#010101" size="10.76">
    <point x="141.5" y="131.5" pressure="0.91"/>
    <point x="141.52" y="128.81" pressure="0.91"/>
  </stroke>
  <stroke id="25" atlas="0" sx="317" sy="131" w="18" h="16" x="123" y="195" layer="0" colour="#C95B24" size="10.76">
    <point x="133.5" y="202.5" pressure="0.91"/>
    <point x="130.91" y="203.22" pressure="0.91"/>
  </stroke>
  <stroke id="26" atlas="0" sx="336" sy="131" w="18" h="16" x="59" y="82" layer="0" colour="#A29A96" size="10.76">
    <point x="69.5" y="90.5" pressure="0.91"/>
    <point x="66.91" y="89.77" pressure="0.91"/>
  </stroke>
  <stroke id="27" atlas="0" sx="1683" sy="196" w="8" h="8" x="312" y="0" layer="0" colour="#5E5853" size="10.76">
    <point x="319.5" y="0.5" pressure="0.91"/>
    <point x="319.72" y="0.0" pressure="0.91"/>
  </stroke>
  <stroke id="28" atlas="0" sx="1611" sy="19" w="16" h="18" x="29" y="149" layer="0" colour="#BA8D7A" size="10.76">
    <point x="36.5" y="156.5" pressure="0.91"/>
    <point x="36.98" y="159.15" pressure="0.91"/>
  </stroke>
  <stroke id="29" atlas="0" sx="1268" sy="76" w="18" h="17" x="98" y="14" layer="0" colour="#D3CAC2" size="10.76">
    <point x="105.5" y="23.5" pressure="0.91"/>
    <point x="107.64" y="21.86" pressure="0.91"/>
  </stroke>
  <stroke id="30" atlas="0" sx="355" sy="131" w="18" h="16" x="47" y="52" layer="0" colour="#B5AAA5" size="10.76">
    <point x="57.5" y="59.5" pressure="0.91"/>
    <point x="54.83" y="59.84" pressure="0.91"/>
  </stroke>
  <stroke id="31" atlas="0" sx="1628" sy="19" w="16" h="18" x="40" y="55" layer="0" colour="#999189" size="10.76">
    <point x="48.5" y="62.5" pressure="0.91"/>
    <point x="48.44" y="65.19" pressure="0.91"/>
  </stroke>
  <stroke id="32" atlas="0" sx="1007" sy="113" w="17" h="17" x="186" y="0" layer="0" colour="#D4C6C7" size="10.76">
    <point x="193.5" y="6.5" pressure="0.91"/>
    <point x="194.88" y="8.81" pressure="0.91"/>
  </stroke>
  <stroke id="33" atlas="0" sx="374" sy="131" w="18" h="16" x="138" y="116" layer="0" colour="#000000" size="10.76">
    <point x="145.5" y="124.5" pressure="0.91"/>
    <point x="148.18" y="124.28" pressure="0.91"/>
  </stroke>
  <stroke id="34" atlas="0" sx="1645" sy="19" w="16" h="18" x="297" y="63" layer="0" colour="#C9C5C6" size="10.76">
    <point x="305.5" y="73.5" pressure="0.91"/>
    <point x="305.18" y="70.83" pressure="0.91"/>
  </stroke>
  <stroke id="35" atlas="0" sx="1287" sy="76" w="18" h="17" x="164" y="205" layer="0" colour="#A14937" size="10.76">
    <point x="171.5" y="212.5" pressure="0.91"/>
    <point x="173.59" y="214.19" pressure="0.91"/>
  </stroke>
  <stroke id="36" atlas="0" sx="938" sy="76" w="14" h="18" x="0" y="96" layer="0" colour="#F0E3ED" size="10.76">
    <point x="6.5" y="106.5" pressure="0.91"/>
    <point x="6.25" y="103.82" pressure="0.91"/>
  </stroke>
  <stroke id="37" atlas="0" sx="1662" sy="19" w="16" h="18" x="104" y="131" layer="0" colour="#000000" size="10.76">
    <point x="112.5" y="141.5" pressure="0.91"/>
    <point x="112.15" y="138.83" pressure="0.91"/>
  </stroke>
  <stroke id="38" atlas="0" sx="90" sy="0" w="17" h="18" x="9" y="21" layer="0" colour="#070513" size="10.76">
    <point x="18.5" y="28.5" pressure="0.91"/>
    <point x="16.78" y="30.57" pressure="0.91"/>
  </stroke>
  <stroke id="39" atlas="0" sx="108" sy="0" w="17" h="18" x="256" y="143" layer="0" colour="#272523" size="10.76">
    <point x="263.5" y="150.5" pressure="0.91"/>
    <point x="265.13" y="152.64" pressure="0.91"/>
  </stroke>
  <stroke id="40" atlas="0" sx="1306" sy="76" w="18" h="17" x="48" y="182" layer="0" colour="#DE8B52" size="10.76">
    <point x="58.5" y="189.5" pressure="0.91"/>
    <point x="56.3" y="191.05" pressure="0.91"/>
  </stroke>
  <stroke id="41" atlas="0" sx="1025" sy="113" w="17" h="17" x="170" y="185" layer="0" colour="#D44C2C" size="10.76">
    <point x="177.5" y="194.5" pressure="0.91"/>
    <point x="179.35" y="192.55" pressure="0.91"/>
  </stroke>
  <stroke id="42" atlas="0" sx="1679" sy="19" w="16" h="18" x="297" y="82" layer="0" colour="#CCC9C2" size="10.76">
    <point x="305.5" y="92.5" pressure="0.91"/>
    <point x="304.73" y="89.92" pressure="0.91"/>
  </stroke>
  <stroke id="43" atlas="0" sx="126" sy="0" w="17" h="18" x="128" y="140" layer="0" colour="#242218" size="10.76">
    <point x="137.5" y="150.5" pressure="0.91"/>
    <point x="135.95" y="148.3" pressure="0.91"/>
  </stroke>
  <stroke id="44" atlas="0" sx="1465" sy="196" w="17" h="9" x="122" y="231" layer="0" colour="#833A5B" size="10.76">
    <point x="129.5" y="238.5" pressure="0.91"/>
    <point x="130.64" y="239.99" pressure="0.91"/>
  </stroke>
  <stroke id="45" atlas="0" sx="1141" sy="76" w="12" h="18" x="0" y="72" layer="0" colour="#271641" size="10.76">
    <point x="2.5" y="82.5" pressure="0.91"/>
    <point x="4.09" y="80.33" pressure="0.91"/>
  </stroke>
  <stroke id="46" atlas="0" sx="1696" sy="19" w="16" h="18" x="44" y="203" layer="0" colour="#EE9B50" size="10.76">
    <point x="52.5" y="213.5" pressure="0.91"/>
    <point x="52.15" y="210.83" pressure="0.91"/>
  </stroke>
  <stroke id="47" atlas="0" sx="144" sy="0" w="17" h="18" x="55" y="211" layer="0" colour="#DB3A3B" size="10.76">
    <point x="62.5" y="221.5" pressure="0.91"/>
    <point x="63.63" y="219.06" pressure="0.91"/>
  </stroke>
  <stroke id="48" atlas="0" sx="1713" sy="19" w="16" h="18" x="85" y="172" layer="0" colour="#EF9C42" size="10.76">
    <point x="93.5" y="182.5" pressure="0.91"/>
    <point x="93.18" y="179.83" pressure="0.91"/>
  </stroke>
  <stroke id="49" atlas="0" sx="393" sy="131" w="18" h="16" x="201" y="158" layer="0" colour="#BD5544" size="10.76">
    <point x="208.5" y="166.5" pressure="0.91"/>
    <point x="211.17" y="166.14" pressure="0.91"/>
  </stroke>
  <stroke id="50" atlas="0" sx="1730" sy="19" w="16" h="18" x="92" y="111" layer="0" colour="#14110F" size="10.76">
    <point x="100.5" y="121.5" pressure="0.91"/>
    <point x="99.71" y="118.93" pressure="0.91"/>
  </stroke>
  <stroke id="51" atlas="0" sx="1747" sy="19" w="16" h="18" x="79" y="163" layer="0" colour="#DE4946" size="10.76">
    <point x="87.5" y="173.5" pressure="0.91"/>
    <point x="86.77" y="170.91" pressure="0.91"/>
  </stroke>
  <stroke id="52" atlas="0" sx="1764" sy="19" w="16" h="18" x="102" y="51" layer="0" colour="#5C481E" size="10.76">
    <point x="110.5" y="58.5" pressure="0.91"/>
    <point x="110.15" y="61.17" pressure="0.91"/>
  </stroke>
  <stroke id="53" atlas="0" sx="1781" sy="19" w="16" h="18" x="259" y="180" layer="0" colour="#000000" size="10.76">
    <point x="266.5" y="190.5" pressure="0.91"/>
    <point x="266.98" y="187.85" pressure="0.91"/>
  </stroke>
  <stroke id="54" atlas="0" sx="1798" sy="19" w="16" h="18" x="275" y="39" layer="0" colour="#8D8989" size="10.76">
    <point x="282.5" y="49.5" pressure="0.91"/>
    <point x="282.98" y="46.85" pressure="0.91"/>
  </stroke>
  <stroke id="55" atlas="0" sx="162" sy="0" w="17" h="18" x="25" y="171" layer="0" colour="#D76748" size="10.76">
    <point x="32.5" y="178.5" pressure="0.91"/>
    <point x="34.21" y="180.58" pressure="0.91"/>
  </stroke>
  <stroke id="56" atlas="0" sx="180" sy="0" w="17" h="18" x="211" y="96" layer="0" colour="#E2D6CE" size="10.76">
    <point x="218.5" y="106.5" pressure="0.91"/>
    <point x="219.98" y="104.25" pressure="0.91"/>
  </stroke>
  <stroke id="57" atlas="0" sx="198" sy="0" w="17" h="18" x="16" y="141" layer="0" colour="#D3BCBC" size="10.76">
    <point x="25.5" y="148.5" pressure="0.91"/>
    <point x="23.77" y="150.56" pressure="0.91"/>
  </stroke>
  <stroke id="58" atlas="0" sx="412" sy="131" w="18" h="16" x="119" y="167" layer="0" colour="#3D251B" size="10.76">
    <point x="129.5" y="175.5" pressure="0.91"/>
    <point x="126.83" y="175.16" pressure="0.91"/>
  </stroke>
  <stroke id="59" atlas="0" sx="431" sy="131" w="18" h="16" x="122" y="178" layer="0" colour="#7B401F" size="10.76">
    <point x="132.5" y="186.5" pressure="0.91"/>
    <point x="129.82" y="186.26" pressure="0.91"/>
  </stroke>
  <stroke id="60" atlas="0" sx="450" sy="131" w="18" h="16" x="30" y="122" layer="0" colour="#610B1F" size="10.76">
    <point x="40.5" y="130.5" pressure="0.91"/>
    <point x="37.81" y="130.34" pressure="0.91"/>
  </stroke>
  <stroke id="61" atlas="0" sx="1507" sy="183" w="16" h="11" x="42" y="229" layer="0" colour="#F18A50" size="10.76">
    <point x="50.5" y="239.5" pressure="0.91"/>
    <point x="50.18" y="236.83" pressure="0.91"/>
  </stroke>
  <stroke id="62" atlas="0" sx="1815" sy="19" w="16" h="18" x="158" y="130" layer="0" colour="#000000" size="10.76">
    <point x="166.5" y="137.5" pressure="0.91"/>
    <point x="166.4" y="140.19" pressure="0.91"/>
  </stroke>
  <stroke id="63" atlas="0" sx="284" sy="166" w="18" h="15" x="189" y="126" layer="0" colour="#E2DAD7" size="10.76">
    <point x="196.5" y="133.5" pressure="0.91"/>
    <point x="199.19" y="133.5" pressure="0.91"/>
  </stroke>
  <stroke id="64" atlas="0" sx="216" sy="0" w="17" h="18" x="302" y="137" layer="0" colour="#99918B" size="10.76">
    <point x="309.5" y="147.5" pressure="0.91"/>
    <point x="310.64" y="145.06" pressure="0.91"/>
  </stroke>
  <stroke id="65" atlas="0" sx="469" sy="131" w="18" h="16" x="205" y="0" layer="0" colour="#E9DBDB" size="10.76">
    <point x="212.5" y="6.5" pressure="0.91"/>
    <point x="214.64" y="8.13" pressure="0.91"/>
  </stroke>
  <stroke id="66" atlas="0" sx="488" sy="131" w="18" h="16" x="236" y="179" layer="0" colour="#271D25" size="10.76">
    <point x="243.5" y="186.5" pressure="0.91"/>
    <point x="246.16" y="186.88" pressure="0.91"/>
  </stroke>
  <stroke id="67" atlas="0" sx="714" sy="76" w="15" h="18" x="24" y="149" layer="0" colour="#AF9A8D" size="10.76">
    <point x="31.5" y="159.5" pressure="0.91"/>
    <point x="31.49" y="156.81" pressure="0.91"/>
  </stroke>
  <stroke id="68" atlas="0" sx="1325" sy="76" w="18" h="17" x="29" y="4" layer="0" colour="#CAC4C2" size="10.76">
    <point x="39.5" y="13.5" pressure="0.91"/>
    <point x="37.04" y="12.41" pressure="0.91"/>
  </stroke>
  <stroke id="69" atlas="0" sx="1344" sy="76" w="18" h="17" x="92" y="160" layer="0" colour="#B75F38" size="10.76">
    <point x="102.5" y="169.5" pressure="0.91"/>
    <point x="100.42" y="167.79" pressure="0.91"/>
  </stroke>
  <stroke id="70" atlas="0" sx="1832" sy="19" w="16" h="18" x="243" y="123" layer="0" colour="#ADAAA9" size="10.76">
    <point x="251.5" y="133.5" pressure="0.91"/>
    <point x="251.4" y="130.81" pressure="0.91"/>
  </stroke>
  <stroke id="71" atlas="0" sx="507" sy="131" w="18" h="16" x="260" y="214" layer="0" colour="#F1EEEC" size="10.76">
    <point x="270.5" y="222.5" pressure="0.91"/>
    <point x="268.0" y="221.51" pressure="0.91"/>
  </stroke>
  <stroke id="72" atlas="0" sx="1849" sy="19" w="16" h="18" x="288" y="64" layer="0" colour="#ACA5A5" size="10.76">
    <point x="296.5" y="74.5" pressure="0.91"/>
    <point x="296.41" y="71.81" pressure="0.91"/>
  </stroke>
  <stroke id="73" atlas="0" sx="234" sy="0" w="17" h="18" x="87" y="1" layer="0" colour="#E1DBD2" size="10.76">
    <point x="96.5" y="8.5" pressure="0.91"/>
    <point x="95.29" y="10.9" pressure="0.91"/>
  </stroke>
  <stroke id="74" atlas="0" sx="526" sy="131" w="18" h="16" x="142" y="63" layer="0" colour="#CBA996" size="10.76">
    <point x="152.5" y="70.5" pressure="0.91"/>
    <point x="149.81" y="70.63" pressure="0.91"/>
  </stroke>
  <stroke id="75" atlas="0" sx="545" sy="131" w="18" h="16" x="39" y="0" layer="0" colour="#ADABAC" size="10.76">
    <point x="49.5" y="7.5" pressure="0.91"/>
    <point x="46.88" y="8.1" pressure="0.91"/>
  </stroke>
  <stroke id="76" atlas="0" sx="252" sy="0" w="17" h="18" x="176" y="221" layer="0" colour="#7E6C87" size="10.76">
    <point x="183.5" y="228.5" pressure="0.91"/>
    <point x="184.8" y="230.85" pressure="0.91"/>
  </stroke>
  <stroke id="77" atlas="0" sx="1866" sy="19" w="16" h="18" x="3" y="127" layer="0" colour="#B4A5A7" size="10.76">
    <point x="10.5" y="137.5" pressure="0.91"/>
    <point x="10.58" y="134.81" pressure="0.91"/>
  </stroke>
  <stroke id="78" atlas="0" sx="270" sy="0" w="17" h="18" x="108" y="105" layer="0" colour="#3E2E28" size="10.76">
    <point x="115.5" y="112.5" pressure="0.91"/>
    <point x="116.69" y="114.91" pressure="0.91"/>
  </stroke>
  <stroke id="79" atlas="0" sx="564" sy="131" w="18" h="16" x="53" y="89" layer="0" colour="#B5AEAE" size="10.76">
    <point x="63.5" y="97.5" pressure="0.91"/>
    <point x="60.85" y="97.04" pressure="0.91"/>
  </stroke>
  <stroke id="80" atlas="0" sx="1883" sy="19" w="16" h="18" x="293" y="89" layer="0" colour="#CECAC0" size="10.76">
    <point x="301.5" y="99.5" pressure="0.91"/>
    <point x="300.64" y="96.95" pressure="0.91"/>
  </stroke>
  <stroke id="81" atlas="0" sx="583" sy="131" w="18" h="16" x="108" y="139" layer="0" colour="#1D1310" size="10.76">
    <point x="118.5" y="147.5" pressure="0.91"/>
    <point x="115.93" y="146.71" pressure="0.91"/>
  </stroke>
  <stroke id="82" atlas="0" sx="180" sy="131" w="11" h="17" x="309" y="63" layer="0" colour="#B9B6B7" size="10.76">
    <point x="319.5" y="72.5" pressure="0.91"/>
    <point x="317.13" y="71.24" pressure="0.91"/>
  </stroke>
  <stroke id="83" atlas="0" sx="953" sy="76" w="14" h="18" x="0" y="216" layer="0" colour="#F6E4F5" size="10.76">
    <point x="5.5" y="226.5" pressure="0.91"/>
    <point x="5.89" y="223.84" pressure="0.91"/>
  </stroke>
  <stroke id="84" atlas="0" sx="288" sy="0" w="17" h="18" x="219" y="120" layer="0" colour="#F1ECEF" size="10.76">
    <point x="228.5" y="127.5" pressure="0.91"/>
    <point x="227.13" y="129.81" pressure="0.91"/>
  </stroke>
  <stroke id="85" atlas="0" sx="602" sy="131" w="18" h="16" x="211" y="224" layer="0" colour="#300D0C" size="10.76">
    <point x="218.5" y="231.5" pressure="0.91"/>
    <point x="221.16" y="231.93" pressure="0.91"/>
  </stroke>
  <stroke id="86" atlas="0" sx="1363" sy="76" w="18" h="17" x="66" y="55" layer="0" colour="#C6B9B8" size="10.76">
    <point x="73.5" y="62.5" pressure="0.91"/>
    <point x="75.79" y="63.91" pressure="0.91"/>
  </stroke>
  <stroke id="87" atlas="0" sx="1321" sy="166" w="17" h="12" x="289" y="0" layer="0" colour="#887977" size="10.76">
    <point x="298.5" y="4.5" pressure="0.91"/>
    <point x="296.79" y="2.43" pressure="0.91"/>
  </stroke>
  <stroke id="88" atlas="0" sx="1382" sy="76" w="18" h="17" x="56" y="69" layer="0" colour="#AEAA9F" size="10.76">
    <point x="66.5" y="76.5" pressure="0.91"/>
    <point x="64.15" y="77.8" pressure="0.91"/>
  </stroke>
  <stroke id="89" atlas="0" sx="621" sy="131" w="18" h="16" x="260" y="200" layer="0" colour="#000000" size="10.76">
    <point x="270.5" y="208.5" pressure="0.91"/>
    <point x="267.91" y="207.79" pressure="0.91"/>
  </stroke>
  <stroke id="90" atlas="0" sx="306" sy="0" w="17" h="18" x="222" y="202" layer="0" colour="#483931" size="10.76">
    <point x="231.5" y="212.5" pressure="0.91"/>
    <point x="230.13" y="210.18" pressure="0.91"/>
  </stroke>
  <stroke id="91" atlas="0" sx="192" sy="131" w="11" h="17" x="309" y="50" layer="0" colour="#808183" size="10.76">
    <point x="319.5" y="59.5" pressure="0.91"/>
    <point x="317.05" y="58.39" pressure="0.91"/>
  </stroke>
  <stroke id="92" atlas="0" sx="640" sy="131" w="18" h="16" x="192" y="71" layer="0" colour="#CDC6B9" size="10.76">
    <point x="202.5" y="79.5" pressure="0.91"/>
    <point x="199.88" y="78.89" pressure="0.91"/>
  </stroke>
  <stroke id="93" atlas="0" sx="1043" sy="113" w="17" h="17" x="289" y="127" layer="0" colour="#B2AEA2" size="10.76">
    <point x="296.5" y="136.5" pressure="0.91"/>
    <point x="298.39" y="134.59" pressure="0.91"/>
  </stroke>
  <stroke id="94" atlas="0" sx="1900" sy="19" w="16" h="18" x="234" y="13" layer="0" colour="#F2E9E2" size="10.76">
    <point x="241.5" y="23.5" pressure="0.91"/>
    <point x="242.01" y="20.86" pressure="0.91"/>
  </stroke>
  <stroke id="95" atlas="0" sx="324" sy="0" w="17" h="18" x="250" y="48" layer="0" colour="#362206" size="10.76">
    <point x="257.5" y="55.5" pressure="0.91"/>
    <point x="259.27" y="57.53" pressure="0.91"/>
  </stroke>
  <stroke id="96" atlas="0" sx="219" sy="166" w="9" h="16" x="311" y="157" layer="0" colour="#85797A" size="10.76">
    <point x="318.5" y="165.5" pressure="0.91"/>
    <point x="319.99" y="165.26" pressure="0.91"/>
  </stroke>
  <stroke id="97" atlas="0" sx="1401" sy="76" w="18" h="17" x="165" y="146" layer="0" colour="#726C66" size="10.76">
    <point x="175.5" y="153.5" pressure="0.91"/>
    <point x="173.03" y="154.56" pressure="0.91"/>
  </stroke>
  <stroke id="98" atlas="0" sx="1140" sy="166" w="17" h="13" x="211" y="0" layer="0" colour="#F4EDE7" size="10.76">
    <point x="218.5" y="2.5" pressure="0.91"/>
    <point x="219.53" y="4.98" pressure="0.91"/>
  </stroke>
  <stroke id="99" atlas="0" sx="1420" sy="76" w="18" h="17" x="250" y="21" layer="0" colour="#5C3A24" size="10.76">
    <point x="257.5" y="30.5" pressure="0.91"/>
    <point x="259.85" y="29.18" pressure="0.91"/>
  </stroke>
  <stroke id="100" atlas="0" sx="1439" sy="76" w="18" h="17" x="171" y="216" layer="0" colour="#634B5E" size="10.76">
    <point x="178.5" y="225.5" pressure="0.91"/>
    <point x="180.7" y="223.96" pressure="0.91"/>
  </stroke>
  <stroke id="101" atlas="0" sx="1917" sy="19" w="16" h="18" x="258" y="15" layer="0" colour="#66400B" size="10.76">
    <point x="266.5" y="25.5" pressure="0.91"/>
    <point x="266.19" y="22.83" pressure="0.91"/>
  </stroke>
  <stroke id="102" atlas="0" sx="1934" sy="19" w="16" h="18" x="60" y="26" layer="0" colour="#CBBEB5" size="10.76">
    <point x="67.5" y="33.5" pressure="0.91"/>
    <point x="67.59" y="36.19" pressure="0.91"/>
  </stroke>
  <stroke id="103" atlas="0" sx="659" sy="131" w="18" h="16" x="218" y="73" layer="0" colour="#B6B0A6" size="10.76">
    <point x="228.5" y="81.5" pressure="0.91"/>
    <point x="225.98" y="80.55" pressure="0.91"/>
  </stroke>
  <stroke id="104" atlas="0" sx="1951" sy="19" w="16" h="18" x="40" y="116" layer="0" colour="#73210E" size="10.76">
    <point x="48.5" y="126.5" pressure="0.91"/>
    <point x="48.32" y="123.82" pressure="0.91"/>
  </stroke>
  <stroke id="105" atlas="0" sx="1968" sy="19" w="16" h="18" x="4" y="108" layer="0" colour="#D5C5C2" size="10.76">
    <point x="11.5" y="118.5" pressure="0.91"/>
    <point x="11.66" y="115.81" pressure="0.91"/>
  </stroke>
  <stroke id="106" atlas="0" sx="1458" sy="76" w="18" h="17" x="267" y="195" layer="0" colour="#151515" size="10.76">
    <point x="277.5" y="204.5" pressure="0.91"/>
    <point x="275.18" y="203.14" pressure="0.91"/>
  </stroke>
  <stroke id="107" atlas="0" sx="1339" sy="166" w="17" h="12" x="301" y="0" layer="0" colour="#A39892" size="10.76">
    <point x="310.5" y="4.5" pressure="0.91"/>
    <point x="309.31" y="2.09" pressure="0.91"/>
  </stroke>
  <stroke id="108" atlas="0" sx="342" sy="0" w="17" h="18" x="206" y="115" layer="0" colour="#BBB7B1" size="10.76">
    <point x="215.5" y="125.5" pressure="0.91"/>
    <point x="213.99" y="123.28" pressure="0.91"/>
  </stroke>
  <stroke id="109" atlas="0" sx="1985" sy="19" w="16" h="18" x="117" y="219" layer="0" colour="#83496E" size="10.76">
    <point x="124.5" y="229.5" pressure="0.91"/>
    <point x="124.88" y="226.84" pressure="0.91"/>
  </stroke>
  <stroke id="110" atlas="0" sx="1477" sy="76" w="18" h="17" x="281" y="27" layer="0" colour="#B6B2B4" size="10.76">
    <point x="291.5" y="36.5" pressure="0.91"/>
    <point x="289.3" y="34.95" pressure="0.91"/>
  </stroke>
  <stroke id="111" atlas="0" sx="968" sy="76" w="14" h="18" x="306" y="8" layer="0" colour="#928788" size="10.76">
    <point x="314.5" y="18.5" pressure="0.91"/>
    <point x="313.74" y="15.92" pressure="0.91"/>
  </stroke>
  <stroke id="112" atlas="0" sx="2002" sy="19" w="16" h="18" x="233" y="43" layer="0" colour="#C6C2C6" size="10.76">
    <point x="241.5" y="53.5" pressure="0.91"/>
    <point x="240.7" y="50.93" pressure="0.91"/>
  </stroke>
  <stroke id="113" atlas="0" sx="360" sy="0" w="17" h="18" x="217" y="168" layer="0" colour="#D7BEBC" size="10.76">
    <point x="224.5" y="178.5" pressure="0.91"/>
    <point x="225.96" y="176.24" pressure="0.91"/>
  </stroke>
  <stroke id="114" atlas="0" sx="1411" sy="166" w="16" h="12" x="23" y="0" layer="0" colour="#7E7979" size="10.76">
    <point x="31.5" y="1.5" pressure="0.91"/>
    <point x="31.13" y="4.16" pressure="0.91"/>
  </stroke>
  <stroke id="115" atlas="0" sx="1496" sy="76" w="18" h="17" x="121" y="144" layer="0" colour="#1A1918" size="10.76">
    <point x="131.5" y="153.5" pressure="0.91"/>
    <point x="129.15" y="152.18" pressure="0.91"/>
  </stroke>
  <stroke id="116" atlas="0" sx="2019" sy="19" w="16" h="18" x="73" y="222" layer="0" colour="#D9813B" size="10.76">
    <point x="80.5" y="229.5" pressure="0.91"/>
    <point x="80.97" y="232.15" pressure="0.91"/>
  </stroke>
  <stroke id="117" atlas="0" sx="1428" sy="166" w="16" h="12" x="259" y="0" layer="0" colour="#857257" size="10.76">
    <point x="266.5" y="1.5" pressure="0.91"/>
    <point x="267.31" y="4.07" pressure="0.91"/>
  </stroke>
  <stroke id="118" atlas="0" sx="183" sy="166" w="11" h="16" x="309" y="173" layer="0" colour="#000000" size="10.76">
    <point x="316.5" y="181.5" pressure="0.91"/>
    <point x="319.05" y="180.63" pressure="0.91"/>
  </stroke>
  <stroke id="119" atlas="0" sx="0" sy="38" w="16" h="18" x="10" y="181" layer="0" colour="#6D0C24" size="10.76">
    <point x="18.5" y="188.5" pressure="0.91"/>
    <point x="17.49" y="190.99" pressure="0.91"/>
  </stroke>
  <stroke id="120" atlas="0" sx="378" sy="0" w="17" h="18" x="30" y="187" layer="0" colour="#F64F47" size="10.76">
    <point x="37.5" y="194.5" pressure="0.91"/>
    <point x="39.18" y="196.6" pressure="0.91"/>
  </stroke>
  <stroke id="121" atlas="0" sx="678" sy="131" w="18" h="16" x="239" y="186" layer="0" colour="#000000" size="10.76">
    <point x="246.5" y="194.5" pressure="0.91"/>
    <point x="249.17" y="194.19" pressure="0.91"/>
  </stroke>
  <stroke id="122" atlas="0" sx="1515" sy="76" w="18" h="17" x="175" y="78" layer="0" colour="#B4AEA7" size="10.76">
    <point x="185.5" y="87.5" pressure="0.91"/>
    <point x="183.05" y="86.4" pressure="0.91"/>
  </stroke>
  <stroke id="123" atlas="0" sx="17" sy="38" w="16" h="18" x="87" y="35" layer="0" colour="#C3B49C" size="10.76">
    <point x="94.5" y="45.5" pressure="0.91"/>
    <point x="94.56" y="42.81" pressure="0.91"/>
  </stroke>
  <stroke id="124" atlas="0" sx="970" sy="166" w="9" h="15" x="311" y="167" layer="0" colour="#12110F" size="10.76">
    <point x="318.5" y="174.5" pressure="0.91"/>
    <point x="319.99" y="174.51" pressure="0.91"/>
  </stroke>
  <stroke id="125" atlas="0" sx="396" sy="0" w="17" h="18" x="293" y="142" layer="0" colour="#A29894" size="10.76">
    <point x="300.5" y="152.5" pressure="0.91"/>
    <point x="302.22" y="150.43" pressure="0.91"/>
  </stroke>
  <stroke id="126" atlas="0" sx="414" sy="0" w="17" h="18" x="53" y="134" layer="0" colour="#BF7253" size="10.76">
    <point x="62.5" y="141.5" pressure="0.91"/>
    <point x="61.15" y="143.83" pressure="0.91"/>
  </stroke>
  <stroke id="127" atlas="0" sx="432" sy="0" w="17" h="18" x="194" y="158" layer="0" colour="#C64A48" size="10.76">
    <point x="201.5" y="165.5" pressure="0.91"/>
    <point x="202.68" y="167.92" pressure="0.91"/>
  </stroke>
  <stroke id="128" atlas="0" sx="450" sy="0" w="17" h="18" x="73" y="3" layer="0" colour="#A59A97" size="10.76">
    <point x="82.5" y="10.5" pressure="0.91"/>
    <point x="80.98" y="12.72" pressure="0.91"/>
  </stroke>
  <stroke id="129" atlas="0" sx="730" sy="76" w="15" h="18" x="0" y="206" layer="0" colour="#E1D0D6" size="10.76">
    <point x="7.5" y="216.5" pressure="0.91"/>
    <point x="7.36" y="213.81" pressure="0.91"/>
  </stroke>
  <stroke id="130" atlas="0" sx="1194" sy="166" w="16" h="13" x="91" y="227" layer="0" colour="#8666A1" size="10.76">
    <point x="98.5" y="237.5" pressure="0.91"/>
    <point x="99.51" y="235.01" pressure="0.91"/>
  </stroke>
  <stroke id="131" atlas="0" sx="697" sy="131" w="18" h="16" x="277" y="175" layer="0" colour="#000000" size="10.76">
    <point x="284.5" y="183.5" pressure="0.91"/>
    <point x="287.18" y="183.24" pressure="0.91"/>
  </stroke>
  <stroke id="132" atlas="0" sx="716" sy="131" w="18" h="16" x="146" y="160" layer="0" colour="#565154" size="10.76">
    <point x="153.5" y="167.5" pressure="0.91"/>
    <point x="156.19" y="167.65" pressure="0.91"/>
  </stroke>
  <stroke id="133" atlas="0" sx="34" sy="38" w="16" h="18" x="223" y="177" layer="0" colour="#615250" size="10.76">
    <point x="230.5" y="187.5" pressure="0.91"/>
    <point x="231.23" y="184.91" pressure="0.91"/>
  </stroke>
  <stroke id="134" atlas="0" sx="735" sy="131" w="18" h="16" x="18" y="8" layer="0" colour="#655B63" size="10.76">
    <point x="25.5" y="15.5" pressure="0.91"/>
    <point x="28.18" y="15.75" pressure="0.91"/>
  </stroke>
  <stroke id="135" atlas="0" sx="468" sy="0" w="17" h="18" x="182" y="209" layer="0" colour="#9F90A3" size="10.76">
    <point x="191.5" y="219.5" pressure="0.91"/>
    <point x="190.42" y="217.04" pressure="0.91"/>
  </stroke>
  <stroke id="136" atlas="0" sx="1534" sy="76" w="18" h="17" x="14" y="15" layer="0" colour="#160F39" size="10.76">
    <point x="21.5" y="22.5" pressure="0.91"/>
    <point x="23.91" y="23.7" pressure="0.91"/>
  </stroke>
  <stroke id="137" atlas="0" sx="754" sy="131" w="18" h="16" x="186" y="68" layer="0" colour="#D6CAC2" size="10.76">
    <point x="196.5" y="76.5" pressure="0.91"/>
    <point x="193.81" y="76.39" pressure="0.91"/>
  </stroke>
  <stroke id="138" atlas="0" sx="1061" sy="113" w="17" h="17" x="101" y="164" layer="0" colour="#592D18" size="10.76">
    <point x="110.5" y="173.5" pressure="0.91"/>
    <point x="108.64" y="171.56" pressure="0.91"/>
  </stroke>
  <stroke id="139" atlas="0" sx="773" sy="131" w="18" h="16" x="132" y="98" layer="0" colour="#B89488" size="10.76">
    <point x="139.5" y="106.5" pressure="0.91"/>
    <point x="142.01" y="105.54" pressure="0.91"/>
  </stroke>
  <stroke id="140" atlas="0" sx="1553" sy="76" w="18" h="17" x="145" y="27" layer="0" colour="#C6B27F" size="10.76">
    <point x="155.5" y="36.5" pressure="0.91"/>
    <point x="153.08" y="35.33" pressure="0.91"/>
  </stroke>
  <stroke id="141" atlas="0" sx="486" sy="0" w="17" h="18" x="131" y="133" layer="0" colour="#281E14" size="10.76">
    <point x="138.5" y="143.5" pressure="0.91"/>
    <point x="139.72" y="141.1" pressure="0.91"/>
  </stroke>
  <stroke id="142" atlas="0" sx="51" sy="38" w="16" h="18" x="73" y="58" layer="0" colour="#B7AAA8" size="10.76">
    <point x="80.5" y="65.5" pressure="0.91"/>
    <point x="80.66" y="68.19" pressure="0.91"/>
  </stroke>
  <stroke id="143" atlas="0" sx="68" sy="38" w="16" h="18" x="157" y="70" layer="0" colour="#855F53" size="10.76">
    <point x="164.5" y="80.5" pressure="0.91"/>
    <point x="164.69" y="77.82" pressure="0.91"/>
  </stroke>
  <stroke id="144" atlas="0" sx="239" sy="166" w="8" h="16" x="312" y="129" layer="0" colour="#A19493" size="10.76">
    <point x="319.5" y="137.5" pressure="0.91"/>
    <point x="319.99" y="136.57" pressure="0.91"/>
  </stroke>
  <stroke id="145" atlas="0" sx="504" sy="0" w="17" h="18" x="54" y="49" layer="0" colour="#C6BBB4" size="10.76">
    <point x="63.5" y="56.5" pressure="0.91"/>
    <point x="61.86" y="58.63" pressure="0.91"/>
  </stroke>
  <stroke id="146" atlas="0" sx="746" sy="76" w="15" h="18" x="143" y="220" layer="0" colour="#F19289" size="10.76">
    <point x="150.5" y="227.5" pressure="0.91"/>
    <point x="150.51" y="230.19" pressure="0.91"/>
  </stroke>
  <stroke id="147" atlas="0" sx="1524" sy="183" w="16" h="11" x="2" y="229" layer="0" colour="#DFC5C7" size="10.76">
    <point x="9.5" y="239.5" pressure="0.91"/>
    <point x="9.53" y="236.81" pressure="0.91"/>
  </stroke>
  <stroke id="148" atlas="0" sx="792" sy="131" w="18" h="16" x="55" y="77" layer="0" colour="#C7BBB7" size="10.76">
    <point x="65.5" y="84.5" pressure="0.91"/>
    <point x="62.82" y="84.71" pressure="0.91"/>
  </stroke>
  <stroke id="149" atlas="0" sx="1245" sy="166" w="18" h="12" x="168" y="0" layer="0" colour="#D9CFCF" size="10.76">
    <point x="175.5" y="3.5" pressure="0.91"/>
    <point x="178.19" y="3.66" pressure="0.91"/>
  </stroke>
  <stroke id="150" atlas="0" sx="522" sy="0" w="17" h="18" x="112" y="12" layer="0" colour="#5E5942" size="10.76">
    <point x="119.5" y="22.5" pressure="0.91"/>
    <point x="120.99" y="20.26" pressure="0.91"/>
  </stroke>
  <stroke id="151" atlas="0" sx="980" sy="166" w="8" h="15" x="312" y="220" layer="0" colour="#000000" size="10.76">
    <point x="319.5" y="227.5" pressure="0.91"/>
    <point x="319.99" y="227.5" pressure="0.91"/>
  </stroke>
  <stroke id="152" atlas="0" sx="1208" sy="196" w="18" h="10" x="27" y="0" layer="0" colour="#898686" size="10.76">
    <point x="37.5" y="1.5" pressure="0.91"/>
    <point x="34.9" y="2.18" pressure="0.91"/>
  </stroke>
  <stroke id="153" atlas="0" sx="85" sy="38" w="16" h="18" x="65" y="196" layer="0" colour="#EB744C" size="10.76">
    <point x="72.5" y="206.5" pressure="0.91"/>
    <point x="73.43" y="203.98" pressure="0.91"/>
  </stroke>
  <stroke id="154" atlas="0" sx="102" sy="38" w="16" h="18" x="57" y="173" layer="0" colour="#D16F48" size="10.76">
    <point x="65.5" y="183.5" pressure="0.91"/>
    <point x="65.21" y="180.83" pressure="0.91"/>
  </stroke>
  <stroke id="155" atlas="0" sx="303" sy="166" w="18" h="15" x="253" y="192" layer="0" colour="#000000" size="10.76">
    <point x="260.5" y="199.5" pressure="0.91"/>
    <point x="263.19" y="199.5" pressure="0.91"/>
  </stroke>
  <stroke id="156" atlas="0" sx="1572" sy="76" w="18" h="17" x="217" y="178" layer="0" colour="#D2B9A3" size="10.76">
    <point x="224.5" y="185.5" pressure="0.91"/>
    <point x="226.96" y="186.6" pressure="0.91"/>
  </stroke>
  <stroke id="157" atlas="0" sx="119" sy="38" w="16" h="18" x="242" y="146" layer="0" colour="#363433" size="10.76">
    <point x="250.5" y="156.5" pressure="0.91"/>
    <point x="249.59" y="153.97" pressure="0.91"/>
  </stroke>
  <stroke id="158" atlas="0" sx="1079" sy="113" w="17" h="17" x="46" y="14" layer="0" colour="#B9B3AC" size="10.76">
    <point x="53.5" y="23.5" pressure="0.91"/>
    <point x="55.44" y="21.63" pressure="0.91"/>
  </stroke>
  <stroke id="159" atlas="0" sx="136" sy="38" w="16" h="18" x="6" y="59" layer="0" colour="#180C2E" size="10.76">
    <point x="14.5" y="69.5" pressure="0.91"/>
    <point x="14.15" y="66.83" pressure="0.91"/>
  </stroke>
  <stroke id="160" atlas="0" sx="153" sy="38" w="16" h="18" x="107" y="73" layer="0" colour="#D7B0A4" size="10.76">
    <point x="115.5" y="83.5" pressure="0.91"/>
    <point x="114.65" y="80.95" pressure="0.91"/>
  </stroke>
  <stroke id="161" atlas="0" sx="1097" sy="113" w="17" h="17" x="287" y="137" layer="0" colour="#AAA59B" size="10.76">
    <point x="294.5" y="146.5" pressure="0.91"/>
    <point x="296.43" y="144.63" pressure="0.91"/>
  </stroke>
  <stroke id="162" atlas="0" sx="248" sy="166" w="8" h="16" x="0" y="98" layer="0" colour="#E6DEEA" size="10.76">
    <point x="0.5" y="106.5" pressure="0.91"/>
    <point x="0.0" y="105.78" pressure="0.91"/>
  </stroke>
  <stroke id="163" atlas="0" sx="1591" sy="76" w="18" h="17" x="122" y="30" layer="0" colour="#8B6E41" size="10.76">
    <point x="129.5" y="37.5" pressure="0.91"/>
    <point x="131.88" y="38.76" pressure="0.91"/>
  </stroke>
  <stroke id="164" atlas="0" sx="170" sy="38" w="16" h="18" x="226" y="91" layer="0" colour="#F5ECE4" size="10.76">
    <point x="233.5" y="98.5" pressure="0.91"/>
    <point x="233.68" y="101.18" pressure="0.91"/>
  </stroke>
  <stroke id="165" atlas="0" sx="187" sy="38" w="16" h="18" x="30" y="13" layer="0" colour="#D3CDBE" size="10.76">
    <point x="37.5" y="20.5" pressure="0.91"/>
    <point x="38.11" y="23.12" pressure="0.91"/>
  </stroke>
  <stroke id="166" atlas="0" sx="811" sy="131" w="18" h="16" x="70" y="164" layer="0" colour="#C4413F" size="10.76">
    <point x="77.5" y="171.5" pressure="0.91"/>
    <point x="80.16" y="171.88" pressure="0.91"/>
  </stroke>
  <stroke id="167" atlas="0" sx="540" sy="0" w="17" h="18" x="116" y="191" layer="0" colour="#F04F42" size="10.76">
    <point x="125.5" y="201.5" pressure="0.91"/>
    <point x="124.29" y="199.1" pressure="0.91"/>
  </stroke>
  <stroke id="168" atlas="0" sx="558" sy="0" w="17" h="18" x="30" y="131" layer="0" colour="#A35E65" size="10.76">
    <point x="39.5" y="141.5" pressure="0.91"/>
    <point x="37.8" y="139.42" pressure="0.91"/>
  </stroke>
  <stroke id="169" atlas="0" sx="576" sy="0" w="17" h="18" x="91" y="177" layer="0" colour="#C57538" size="10.76">
    <point x="100.5" y="184.5" pressure="0.91"/>
    <point x="99.19" y="186.85" pressure="0.91"/>
  </stroke>
  <stroke id="170" atlas="0" sx="1115" sy="113" w="17" h="17" x="191" y="218" layer="0" colour="#7E6D88" size="10.76">
    <point x="198.5" y="227.5" pressure="0.91"/>
    <point x="200.51" y="225.71" pressure="0.91"/>
  </stroke>
  <stroke id="171" atlas="0" sx="1133" sy="113" w="17" h="17" x="167" y="113" layer="0" colour="#8C8486" size="10.76">
    <point x="174.5" y="120.5" pressure="0.91"/>
    <point x="176.37" y="122.44" pressure="0.91"/>
  </stroke>
  <stroke id="172" atlas="0" sx="1151" sy="113" w="17" h="17" x="244" y="41" layer="0" colour="#4A4022" size="10.76">
    <point x="251.5" y="50.5" pressure="0.91"/>
    <point x="253.44" y="48.64" pressure="0.91"/>
  </stroke>
  <stroke id="173" atlas="0" sx="594" sy="0" w="17" h="18" x="1" y="195" layer="0" colour="#BF95A2" size="10.76">
    <point x="10.5" y="205.5" pressure="0.91"/>
    <point x="9.12" y="203.19" pressure="0.91"/>
  </stroke>
  <stroke id="174" atlas="0" sx="1058" sy="76" w="13" h="18" x="0" y="116" layer="0" colour="#DCCFD7" size="10.76">
    <point x="5.5" y="126.5" pressure="0.91"/>
    <point x="5.46" y="123.81" pressure="0.91"/>
  </stroke>
  <stroke id="175" atlas="0" sx="1169" sy="113" w="17" h="17" x="213" y="21" layer="0" colour="#A9A199" size="10.76">
    <point x="220.5" y="28.5" pressure="0.91"/>
    <point x="222.38" y="30.42" pressure="0.91"/>
  </stroke>
  <stroke id="176" atlas="0" sx="830" sy="131" w="18" h="16" x="54" y="19" layer="0" colour="#ACA59A" size="10.76">
    <point x="61.5" y="26.5" pressure="0.91"/>
    <point x="64.16" y="26.89" pressure="0.91"/>
  </stroke>
  <stroke id="177" atlas="0" sx="901" sy="166" w="14" h="15" x="306" y="215" layer="0" colour="#121212" size="10.76">
    <point x="313.5" y="222.5" pressure="0.91"/>
    <point x="316.19" y="222.5" pressure="0.91"/>
  </stroke>
  <stroke id="178" atlas="0" sx="612" sy="0" w="17" h="18" x="300" y="51" layer="0" colour="#BAB9BB" size="10.76">
    <point x="309.5" y="61.5" pressure="0.91"/>
    <point x="308.16" y="59.17" pressure="0.91"/>
  </stroke>
  <stroke id="179" atlas="0" sx="204" sy="38" w="16" h="18" x="181" y="118" layer="0" colour="#FFF4F1" size="10.76">
    <point x="189.5" y="125.5" pressure="0.91"/>
    <point x="188.89" y="128.12" pressure="0.91"/>
  </stroke>
  <stroke id="180" atlas="0" sx="221" sy="38" w="16" h="18" x="11" y="48" layer="0" colour="#120830" size="10.76">
    <point x="19.5" y="58.5" pressure="0.91"/>
    <point x="19.08" y="55.84" pressure="0.91"/>
  </stroke>
  <stroke id="181" atlas="0" sx="69" sy="166" w="15" h="16" x="0" y="81" layer="0" colour="#431F44" size="10.76">
    <point x="7.5" y="89.5" pressure="0.91"/>
    <point x="4.89" y="88.86" pressure="0.91"/>
  </stroke>
  <stroke id="182" atlas="0" sx="238" sy="38" w="16" h="18" x="75" y="102" layer="0" colour="#746E7A" size="10.76">
    <point x="82.5" y="112.5" pressure="0.91"/>
    <point x="83.17" y="109.89" pressure="0.91"/>
  </stroke>
  <stroke id="183" atlas="0" sx="1227" sy="196" w="18" h="10" x="100" y="230" layer="0" colour="#7A6DA8" size="10.76">
    <point x="107.5" y="237.5" pressure="0.91"/>
    <point x="109.97" y="238.56" pressure="0.91"/>
  </stroke>
  <stroke id="184" atlas="0" sx="1167" sy="76" w="11" h="18" x="309" y="15" layer="0" colour="#857C7C" size="10.76">
    <point x="318.5" y="25.5" pressure="0.91"/>
    <point x="316.88" y="23.35" pressure="0.91"/>
  </stroke>
  <stroke id="185" atlas="0" sx="1610" sy="76" w="18" h="17" x="281" y="91" layer="0" colour="#CECBBE" size="10.76">
    <point x="291.5" y="100.5" pressure="0.91"/>
    <point x="289.26" y="99.02" pressure="0.91"/>
  </stroke>
  <stroke id="186" atlas="0" sx="1629" sy="76" w="18" h="17" x="111" y="148" layer="0" colour="#746F6C" size="10.76">
    <point x="121.5" y="155.5" pressure="0.91"/>
    <point x="119.09" y="156.69" pressure="0.91"/>
  </stroke>
  <stroke id="187" atlas="0" sx="255" sy="38" w="16" h="18" x="207" y="169" layer="0" colour="#B95948" size="10.76">
    <point x="214.5" y="176.5" pressure="0.91"/>
    <point x="214.87" y="179.16" pressure="0.91"/>
  </stroke>
  <stroke id="188" atlas="0" sx="1541" sy="183" w="16" h="11" x="133" y="229" layer="0" colour="#9C4614" size="10.76">
    <point x="140.5" y="239.5" pressure="0.91"/>
    <point x="140.61" y="236.81" pressure="0.91"/>
  </stroke>
  <stroke id="189" atlas="0" sx="272" sy="38" w="16" h="18" x="198" y="178" layer="0" colour="#E37E3D" size="10.76">
    <point x="206.5" y="188.5" pressure="0.91"/>
    <point x="205.92" y="185.87" pressure="0.91"/>
  </stroke>
  <stroke id="190" atlas="0" sx="289" sy="38" w="16" h="18" x="273" y="46" layer="0" colour="#CFCBC9" size="10.76">
    <point x="281.5" y="56.5" pressure="0.91"/>
    <point x="281.42" y="53.81" pressure="0.91"/>
  </stroke>
  <stroke id="191" atlas="0" sx="306" sy="38" w="16" h="18" x="261" y="47" layer="0" colour="#633C2A" size="10.76">
    <point x="268.5" y="54.5" pressure="0.91"/>
    <point x="268.82" y="57.17" pressure="0.91"/>
  </stroke>
  <stroke id="192" atlas="0" sx="323" sy="38" w="16" h="18" x="298" y="145" layer="0" colour="#89807E" size="10.76">
    <point x="305.5" y="155.5" pressure="0.91"/>
    <point x="306.45" y="152.98" pressure="0.91"/>
  </stroke>
  <stroke id="193" atlas="0" sx="1648" sy="76" w="18" h="17" x="194" y="121" layer="0" colour="#DCD6D6" size="10.76">
    <point x="201.5" y="130.5" pressure="0.91"/>
    <point x="203.62" y="128.84" pressure="0.91"/>
  </stroke>
  <stroke id="194" atlas="0" sx="340" sy="38" w="16" h="18" x="128" y="62" layer="0" colour="#C9A291" size="10.76">
    <point x="135.5" y="72.5" pressure="0.91"/>
    <point x="136.26" y="69.92" pressure="0.91"/>
  </stroke>
  <stroke id="195" atlas="0" sx="849" sy="131" w="18" h="16" x="97" y="218" layer="0" colour="#7861AC" size="10.76">
    <point x="107.5" y="225.5" pressure="0.91"/>
    <point x="104.84" y="225.87" pressure="0.91"/>
  </stroke>
  <stroke id="196" atlas="0" sx="868" sy="131" w="18" h="16" x="101" y="91" layer="0" colour="#000000" size="10.76">
    <point x="108.5" y="99.5" pressure="0.91"/>
    <point x="111.19" y="99.47" pressure="0.91"/>
  </stroke>
  <stroke id="197" atlas="0" sx="357" sy="38" w="16" h="18" x="125" y="212" layer="0" colour="#B77A39" size="10.76">
    <point x="133.5" y="222.5" pressure="0.91"/>
    <point x="133.26" y="219.82" pressure="0.91"/>
  </stroke>
  <stroke id="198" atlas="0" sx="374" sy="38" w="16" h="18" x="153" y="99" layer="0" colour="#95807C" size="10.76">
    <point x="160.5" y="106.5" pressure="0.91"/>
    <point x="161.17" y="109.1" pressure="0.91"/>
  </stroke>
  <stroke id="199" atlas="0" sx="1667" sy="76" w="18" h="17" x="229" y="124" layer="0" colour="#BBB5BB" size="10.76">
    <point x="236.5" y="131.5" pressure="0.91"/>
    <point x="238.84" y="132.84" pressure="0.91"/>
  </stroke>
  <stroke id="200" atlas="0" sx="887" sy="131" w="18" h="16" x="132" y="153" layer="0" colour="#6B6B6E" size="10.76">
    <point x="142.5" y="160.5" pressure="0.91"/>
    <point x="139.81" y="160.65" pressure="0.91"/>
  </stroke>
  <stroke id="201" atlas="0" sx="391" sy="38" w="16" h="18" x="210" y="24" layer="0" colour="#EDE3D6" size="10.76">
    <point x="218.5" y="34.5" pressure="0.91"/>
    <point x="218.07" y="31.84" pressure="0.91"/>
  </stroke>
  <stroke id="202" atlas="0" sx="1686" sy="76" w="18" h="17" x="85" y="17" layer="0" colour="#CCC4BD" size="10.76">
    <point x="92.5" y="24.5" pressure="0.91"/>
    <point x="94.57" y="26.21" pressure="0.91"/>
  </stroke>
  <stroke id="203" atlas="0" sx="1705" sy="76" w="18" h="17" x="58" y="153" layer="0" colour="#FF8559" size="10.76">
    <point x="65.5" y="160.5" pressure="0.91"/>
    <point x="67.77" y="161.94" pressure="0.91"/>
  </stroke>
  <stroke id="204" atlas="0" sx="408" sy="38" w="16" h="18" x="181" y="47" layer="0" colour="#9C9485" size="10.76">
    <point x="189.5" y="54.5" pressure="0.91"/>
    <point x="189.46" y="57.19" pressure="0.91"/>
  </stroke>
  <stroke id="205" atlas="0" sx="1724" sy="76" w="18" h="17" x="214" y="39" layer="0" colour="#C4BEB2" size="10.76">
    <point x="221.5" y="48.5" pressure="0.91"/>
    <point x="223.77" y="47.05" pressure="0.91"/>
  </stroke>
  <stroke id="206" atlas="0" sx="425" sy="38" w="16" h="18" x="22" y="133" layer="0" colour="#8F7D7B" size="10.76">
    <point x="30.5" y="143.5" pressure="0.91"/>
    <point x="30.26" y="140.82" pressure="0.91"/>
  </stroke>
  <stroke id="207" atlas="0" sx="1743" sy="76" w="18" h="17" x="190" y="36" layer="0" colour="#AFA6A4" size="10.76">
    <point x="197.5" y="45.5" pressure="0.91"/>
    <point x="199.97" y="44.42" pressure="0.91"/>
  </stroke>
  <stroke id="208" atlas="0" sx="129" sy="131" w="12" h="17" x="0" y="32" layer="0" colour="#A99BAF" size="10.76">
    <point x="1.5" y="41.5" pressure="0.91"/>
    <point x="3.85" y="40.19" pressure="0.91"/>
  </stroke>
  <stroke id="209" atlas="0" sx="1435" sy="183" w="17" h="11" x="216" y="0" layer="0" colour="#C5B9B9" size="10.76">
    <point x="225.5" y="3.5" pressure="0.91"/>
    <point x="224.13" y="1.19" pressure="0.91"/>
  </stroke>
  <stroke id="210" atlas="0" sx="1762" sy="76" w="18" h="17" x="289" y="154" layer="0" colour="#B8ACAA" size="10.76">
    <point x="296.5" y="163.5" pressure="0.91"/>
    <point x="298.97" y="162.44" pressure="0.91"/>
  </stroke>
  <stroke id="211" atlas="0" sx="630" sy="0" w="17" h="18" x="208" y="201" layer="0" colour="#AF2812" size="10.76">
    <point x="215.5" y="208.5" pressure="0.91"/>
    <point x="216.81" y="210.85" pressure="0.91"/>
  </stroke>
  <stroke id="212" atlas="0" sx="1781" sy="76" w="18" h="17" x="100" y="112" layer="0" colour="#2A2210" size="10.76">
    <point x="110.5" y="121.5" pressure="0.91"/>
    <point x="108.1" y="120.29" pressure="0.91"/>
  </stroke>
  <stroke id="213" atlas="0" sx="442" sy="38" w="16" h="18" x="48" y="93" layer="0" colour="#DFD8D3" size="10.76">
    <point x="55.5" y="100.5" pressure="0.91"/>
    <point x="55.87" y="103.16" pressure="0.91"/>
  </stroke>
  <stroke id="214" atlas="0" sx="906" sy="131" w="18" h="16" x="174" y="161" layer="0" colour="#2D1114" size="10.76">
    <point x="181.5" y="169.5" pressure="0.91"/>
    <point x="184.17" y="169.14" pressure="0.91"/>
  </stroke>
  <stroke id="215" atlas="0" sx="1800" sy="76" w="18" h="17" x="228" y="56" layer="0" colour="#BEB9BB" size="10.76">
    <point x="238.5" y="65.5" pressure="0.91"/>
    <point x="236.07" y="64.36" pressure="0.91"/>
  </stroke>
  <stroke id="216" atlas="0" sx="648" sy="0" w="17" h="18" x="266" y="158" layer="0" colour="#585252" size="10.76">
    <point x="273.5" y="168.5" pressure="0.91"/>
    <point x="274.67" y="166.08" pressure="0.91"/>
  </stroke>
  <stroke id="217" atlas="0" sx="1819" sy="76" w="18" h="17" x="203" y="221" layer="0" colour="#3A1E0A" size="10.76">
    <point x="210.5" y="230.5" pressure="0.91"/>
    <point x="212.81" y="229.13" pressure="0.91"/>
  </stroke>
  <stroke id="218" atlas="0" sx="925" sy="131" w="18" h="16" x="95" y="209" layer="0" colour="#9A4D5F" size="10.76">
    <point x="102.5" y="217.5" pressure="0.91"/>
    <point x="105.1" y="216.83" pressure="0.91"/>
  </stroke>
  <stroke id="219" atlas="0" sx="944" sy="131" w="18" h="16" x="172" y="156" layer="0" colour="#694F5A" size="10.76">
    <point x="179.5" y="164.5" pressure="0.91"/>
    <point x="182.08" y="163.75" pressure="0.91"/>
  </stroke>
  <stroke id="220" atlas="0" sx="963" sy="131" w="18" h="16" x="149" y="152" layer="0" colour="#201F1F" size="10.76">
    <point x="159.5" y="160.5" pressure="0.91"/>
    <point x="156.96" y="159.61" pressure="0.91"/>
  </stroke>
  <stroke id="221" atlas="0" sx="1838" sy="76" w="18" h="17" x="92" y="65" layer="0" colour="#9E978F" size="10.76">
    <point x="102.5" y="74.5" pressure="0.91"/>
    <point x="100.33" y="72.91" pressure="0.91"/>
  </stroke>
  <stroke id="222" atlas="0" sx="1857" sy="76" w="18" h="17" x="104" y="16" layer="0" colour="#A19E87" size="10.76">
    <point x="111.5" y="25.5" pressure="0.91"/>
    <point x="113.91" y="24.3" pressure="0.91"/>
  </stroke>
  <stroke id="223" atlas="0" sx="1518" sy="196" w="13" h="9" x="307" y="231" layer="0" colour="#0E0E0E" size="10.76">
    <point x="314.5" y="238.5" pressure="0.91"/>
    <point x="317.19" y="238.5" pressure="0.91"/>
  </stroke>
  <stroke id="224" atlas="0" sx="982" sy="131" w="18" h="16" x="150" y="165" layer="0" colour="#674A41" size="10.76">
    <point x="157.5" y="173.5" pressure="0.91"/>
    <point x="160.19" y="173.36" pressure="0.91"/>
  </stroke>
  <stroke id="225" atlas="0" sx="1001" sy="131" w="18" h="16" x="10" y="219" layer="0" colour="#FFA7B5" size="10.76">
    <point x="20.5" y="226.5" pressure="0.91"/>
    <point x="17.82" y="226.76" pressure="0.91"/>
  </stroke>
  <stroke id="226" atlas="0" sx="1020" sy="131" w="18" h="16" x="298" y="158" layer="0" colour="#67635F" size="10.76">
    <point x="305.5" y="166.5" pressure="0.91"/>
    <point x="308.16" y="166.12" pressure="0.91"/>
  </stroke>
  <stroke id="227" atlas="0" sx="1039" sy="131" w="18" h="16" x="253" y="202" layer="0" colour="#2D2520" size="10.76">
    <point x="263.5" y="210.5" pressure="0.91"/>
    <point x="260.89" y="209.86" pressure="0.91"/>
  </stroke>
  <stroke id="228" atlas="0" sx="459" sy="38" w="16" h="18" x="264" y="13" layer="0" colour="#403827" size="10.76">
    <point x="271.5" y="20.5" pressure="0.91"/>
    <point x="271.86" y="23.17" pressure="0.91"/>
  </stroke>
  <stroke id="229" atlas="0" sx="476" sy="38" w="16" h="18" x="101" y="126" layer="0" colour="#403936" size="10.76">
    <point x="109.5" y="136.5" pressure="0.91"/>
    <point x="108.54" y="133.99" pressure="0.91"/>
  </stroke>
  <stroke id="230" atlas="0" sx="1644" sy="196" w="13" h="8" x="0" y="0" layer="0" colour="#7C757D" size="10.76">
    <point x="5.5" y="0.5" pressure="0.91"/>
    <point x="5.42" y="0.0" pressure="0.91"/>
  </stroke>
  <stroke id="231" atlas="0" sx="1876" sy="76" w="18" h="17" x="292" y="170" layer="0" colour="#000000" size="10.76">
    <point x="299.5" y="179.5" pressure="0.91"/>
    <point x="301.78" y="178.08" pressure="0.91"/>
  </stroke>
  <stroke id="232" atlas="0" sx="1058" sy="131" w="18" h="16" x="82" y="110" layer="0" colour="#8E8F82" size="10.76">
    <point x="92.5" y="118.5" pressure="0.91"/>
    <point x="89.82" y="118.32" pressure="0.91"/>
  </stroke>
  <stroke id="233" atlas="0" sx="931" sy="166" w="13" h="15" x="307" y="208" layer="0" colour="#171717" size="10.76">
    <point x="314.5" y="215.5" pressure="0.91"/>
    <point x="317.19" y="215.5" pressure="0.91"/>
  </stroke>
  <stroke id="234" atlas="0" sx="1077" sy="131" w="18" h="16" x="81" y="27" layer="0" colour="#E1D1CC" size="10.76">
    <point x="88.5" y="34.5" pressure="0.91"/>
    <point x="91.07" y="35.29" pressure="0.91"/>
  </stroke>
  <stroke id="235" atlas="0" sx="1096" sy="131" w="18" h="16" x="194" y="65" layer="0" colour="#C9C3B5" size="10.76">
    <point x="204.5" y="73.5" pressure="0.91"/>
    <point x="201.86" y="72.98" pressure="0.91"/>
  </stroke>
  <stroke id="236" atlas="0" sx="1115" sy="131" w="18" h="16" x="148" y="147" layer="0" colour="#2B2B29" size="10.76">
    <point x="158.5" y="154.5" pressure="0.91"/>
    <point x="155.82" y="154.73" pressure="0.91"/>
  </stroke>
  <stroke id="237" atlas="0" sx="666" sy="0" w="17" h="18" x="172" y="118" layer="0" colour="#827A7D" size="10.76">
    <point x="179.5" y="125.5" pressure="0.91"/>
    <point x="181.14" y="127.63" pressure="0.91"/>
  </stroke>
  <stroke id="238" atlas="0" sx="684" sy="0" w="17" h="18" x="51" y="36" layer="0" colour="#9B8E89" size="10.76">
    <point x="58.5" y="46.5" pressure="0.91"/>
    <point x="60.22" y="44.43" pressure="0.91"/>
  </stroke>
  <stroke id="239" atlas="0" sx="1895" sy="76" w="18" h="17" x="160" y="76" layer="0" colour="#988B73" size="10.76">
    <point x="170.5" y="83.5" pressure="0.91"/>
    <point x="168.01" y="84.53" pressure="0.91"/>
  </stroke>
  <stroke id="240" atlas="0" sx="1914" sy="76" w="18" h="17" x="274" y="132" layer="0" colour="#9B9A9E" size="10.76">
    <point x="281.5" y="141.5" pressure="0.91"/>
    <point x="283.92" y="140.33" pressure="0.91"/>
  </stroke>
  <stroke id="241" atlas="0" sx="1933" sy="76" w="18" h="17" x="169" y="85" layer="0" colour="#E5DDD9" size="10.76">
    <point x="179.5" y="94.5" pressure="0.91"/>
    <point x="177.11" y="93.26" pressure="0.91"/>
  </stroke>
  <stroke id="242" atlas="0" sx="1952" sy="76" w="18" h="17" x="25" y="204" layer="0" colour="#D75E47" size="10.76">
    <point x="35.5" y="211.5" pressure="0.91"/>
    <point x="33.02" y="212.54" pressure="0.91"/>
  </stroke>
  <stroke id="243" atlas="0" sx="493" sy="38" w="16" h="18" x="227" y="66" layer="0" colour="#C7C0BD" size="10.76">
    <point x="235.5" y="73.5" pressure="0.91"/>
    <point x="235.16" y="76.17" pressure="0.91"/>
  </stroke>
  <stroke id="244" atlas="0" sx="510" sy="38" w="16" h="18" x="299" y="120" layer="0" colour="#AFA79D" size="10.76">
    <point x="307.5" y="130.5" pressure="0.91"/>
    <point x="306.99" y="127.86" pressure="0.91"/>
  </stroke>
  <stroke id="245" atlas="0" sx="1134" sy="131" w="18" h="16" x="4" y="74" layer="0" colour="#35104A" size="10.76">
    <point x="11.5" y="81.5" pressure="0.91"/>
    <point x="14.17" y="81.84" pressure="0.91"/>
  </stroke>
  <stroke id="246" atlas="0" sx="322" sy="166" w="18" h="15" x="26" y="0" layer="0" colour="#B9B4B4" size="10.76">
    <point x="36.5" y="7.5" pressure="0.91"/>
    <point x="33.81" y="7.51" pressure="0.91"/>
  </stroke>
  <stroke id="247" atlas="0" sx="527" sy="38" w="16" h="18" x="178" y="30" layer="0" colour="#867F6C" size="10.76">
    <point x="185.5" y="37.5" pressure="0.91"/>
    <point x="186.23" y="40.09" pressure="0.91"/>
  </stroke>
  <stroke id="248" atlas="0" sx="1971" sy="76" w="18" h="17" x="233" y="58" layer="0" colour="#98989F" size="10.76">
    <point x="243.5" y="67.5" pressure="0.91"/>
    <point x="241.38" y="65.84" pressure="0.91"/>
  </stroke>
  <stroke id="249" atlas="0" sx="142" sy="131" w="12" h="17" x="0" y="23" layer="0" colour="#483F5E" size="10.76">
    <point x="4.5" y="32.5" pressure="0.91"/>
    <point x="2.55" y="30.65" pressure="0.91"/>
  </stroke>
  <stroke id="250" atlas="0" sx="1153" sy="131" w="18" h="16" x="64" y="158" layer="0" colour="#C26241" size="10.76">
    <point x="71.5" y="165.5" pressure="0.91"/>
    <point x="74.18" y="165.76" pressure="0.91"/>
  </stroke>
  <stroke id="251" atlas="0" sx="341" sy="166" w="18" h="15" x="259" y="194" layer="0" colour="#000000" size="10.76">
    <point x="266.5" y="201.5" pressure="0.91"/>
    <point x="269.19" y="201.5" pressure="0.91"/>
  </stroke>
  <stroke id="252" atlas="0" sx="702" sy="0" w="17" h="18" x="166" y="94" layer="0" colour="#EBE3E0" size="10.76">
    <point x="175.5" y="104.5" pressure="0.91"/>
    <point x="173.76" y="102.45" pressure="0.91"/>
  </stroke>
  <stroke id="253" atlas="0" sx="544" sy="38" w="16" h="18" x="161" y="89" layer="0" colour="#F3E7E6" size="10.76">
    <point x="169.5" y="96.5" pressure="0.91"/>
    <point x="168.96" y="99.14" pressure="0.91"/>
  </stroke>
  <stroke id="254" atlas="0" sx="1990" sy="76" w="18" h="17" x="74" y="155" layer="0" colour="#F45245" size="10.76">
    <point x="84.5" y="164.5" pressure="0.91"/>
    <point x="82.33" y="162.91" pressure="0.91"/>
  </stroke>
  <stroke id="255" atlas="0" sx="1172" sy="131" w="18" h="16" x="250" y="184" layer="0" colour="#020202" size="10.76">
    <point x="257.5" y="192.5" pressure="0.91"/>
    <point x="260.05" y="191.64" pressure="0.91"/>
  </stroke>
  <stroke id="256" atlas="0" sx="561" sy="38" w="16" h="18" x="5" y="41" layer="0" colour="#190E37" size="10.76">
    <point x="13.5" y="51.5" pressure="0.91"/>
    <point x="13.31" y="48.82" pressure="0.91"/>
  </stroke>
  <stroke id="257" atlas="0" sx="578" sy="38" w="16" h="18" x="90" y="44" layer="0" colour="#A07F69" size="10.76">
    <point x="97.5" y="54.5" pressure="0.91"/>
    <point x="97.81" y="51.83" pressure="0.91"/>
  </stroke>
  <stroke id="258" atlas="0" sx="595" sy="38" w="16" h="18" x="101" y="76" layer="0" colour="#CAC3C4" size="10.76">
    <point x="108.5" y="86.5" pressure="0.91"/>
    <point x="108.87" y="83.84" pressure="0.91"/>
  </stroke>
  <stroke id="259" atlas="0" sx="2009" sy="76" w="18" h="17" x="118" y="89" layer="0" colour="#BFB28E" size="10.76">
    <point x="125.5" y="96.5" pressure="0.91"/>
    <point x="127.52" y="98.27" pressure="0.91"/>
  </stroke>
  <stroke id="260" atlas="0" sx="1191" sy="131" w="18" h="16" x="257" y="206" layer="0" colour="#2D2B29" size="10.76">
    <point x="267.5" y="214.5" pressure="0.91"/>
    <point x="264.93" y="213.7" pressure="0.91"/>
  </stroke>
  <stroke id="261" atlas="0" sx="1210" sy="131" w="18" h="16" x="243" y="204" layer="0" colour="#4F4C48" size="10.76">
    <point x="253.5" y="212.5" pressure="0.91"/>
    <point x="250.81" y="212.34" pressure="0.91"/>
  </stroke>
  <stroke id="262" atlas="0" sx="1229" sy="131" w="18" h="16" x="204" y="80" layer="0" colour="#F5E9DD" size="10.76">
    <point x="214.5" y="87.5" pressure="0.91"/>
    <point x="211.92" y="88.26" pressure="0.91"/>
  </stroke>
  <stroke id="263" atlas="0" sx="1201" sy="76" w="9" h="18" x="0" y="60" layer="0" colour="#807894" size="10.76">
    <point x="1.5" y="70.5" pressure="0.91"/>
    <point x="1.17" y="67.83" pressure="0.91"/>
  </stroke>
  <stroke id="264" atlas="0" sx="612" sy="38" w="16" h="18" x="179" y="184" layer="0" colour="#D35930" size="10.76">
    <point x="186.5" y="191.5" pressure="0.91"/>
    <point x="187.11" y="194.12" pressure="0.91"/>
  </stroke>
  <stroke id="265" atlas="0" sx="720" sy="0" w="17" h="18" x="13" y="100" layer="0" colour="#60302B" size="10.76">
    <point x="22.5" y="110.5" pressure="0.91"/>
    <point x="21.04" y="108.24" pressure="0.91"/>
  </stroke>
  <stroke id="266" atlas="0" sx="629" sy="38" w="16" h="18" x="9" y="124" layer="0" colour="#928381" size="10.76">
    <point x="16.5" y="131.5" pressure="0.91"/>
    <point x="16.6" y="134.19" pressure="0.91"/>
  </stroke>
  <stroke id="267" atlas="0" sx="1248" sy="131" w="18" h="16" x="244" y="17" layer="0" colour="#937359" size="10.76">
    <point x="251.5" y="24.5" pressure="0.91"/>
    <point x="254.12" y="25.12" pressure="0.91"/>
  </stroke>
  <stroke id="268" atlas="0" sx="646" sy="38" w="16" h="18" x="266" y="101" layer="0" colour="#4D4641" size="10.76">
    <point x="273.5" y="108.5" pressure="0.91"/>
    <point x="273.63" y="111.19" pressure="0.91"/>
  </stroke>
  <stroke id="269" atlas="0" sx="663" sy="38" w="16" h="18" x="175" y="59" layer="0" colour="#48392C" size="10.76">
    <point x="183.5" y="66.5" pressure="0.91"/>
    <point x="182.57" y="69.02" pressure="0.91"/>
  </stroke>
  <stroke id="270" atlas="0" sx="1267" sy="131" w="18" h="16" x="208" y="67" layer="0" colour="#BCB4AB" size="10.76">
    <point x="218.5" y="75.5" pressure="0.91"/>
    <point x="215.83" y="75.14" pressure="0.91"/>
  </stroke>
  <stroke id="271" atlas="0" sx="1340" sy="196" w="17" h="10" x="276" y="230" layer="0" colour="#F5F3EF" size="10.76">
    <point x="283.5" y="237.5" pressure="0.91"/>
    <point x="284.56" y="239.97" pressure="0.91"/>
  </stroke>
  <stroke id="272" atlas="0" sx="1187" sy="113" w="17" h="17" x="284" y="222" layer="0" colour="#595655" size="10.76">
    <point x="293.5" y="231.5" pressure="0.91"/>
    <point x="291.6" y="229.6" pressure="0.91"/>
  </stroke>
  <stroke id="273" atlas="0" sx="680" sy="38" w="16" h="18" x="218" y="207" layer="0" colour="#A05D4E" size="10.76">
    <point x="226.5" y="217.5" pressure="0.91"/>
    <point x="225.84" y="214.89" pressure="0.91"/>
  </stroke>
  <stroke id="274" atlas="0" sx="2028" sy="76" w="18" h="17" x="274" y="204" layer="0" colour="#000000" size="10.76">
    <point x="284.5" y="213.5" pressure="0.91"/>
    <point x="282.24" y="212.05" pressure="0.91"/>
  </stroke>
  <stroke id="275" atlas="0" sx="1246" sy="196" w="18" h="10" x="178" y="230" layer="0" colour="#842419" size="10.76">
    <point x="185.5" y="238.5" pressure="0.91"/>
    <point x="188.19" y="238.38" pressure="0.91"/>
  </stroke>
  <stroke id="276" atlas="0" sx="697" sy="38" w="16" h="18" x="6" y="219" layer="0" colour="#E2BBC6" size="10.76">
    <point x="13.5" y="229.5" pressure="0.91"/>
    <point x="14.13" y="226.89" pressure="0.91"/>
  </stroke>
  <stroke id="277" atlas="0" sx="195" sy="166" w="11" h="16" x="0" y="40" layer="0" colour="#242354" size="10.76">
    <point x="0.5" y="48.5" pressure="0.91"/>
    <point x="3.19" y="48.44" pressure="0.91"/>
  </stroke>
  <stroke id="278" atlas="0" sx="0" sy="95" w="18" h="17" x="85" y="90" layer="0" colour="#5C555D" size="10.76">
    <point x="92.5" y="99.5" pressure="0.91"/>
    <point x="94.8" y="98.11" pressure="0.91"/>
  </stroke>
  <stroke id="279" atlas="0" sx="762" sy="76" w="15" h="18" x="305" y="60" layer="0" colour="#979596" size="10.76">
    <point x="313.5" y="70.5" pressure="0.91"/>
    <point x="313.11" y="67.84" pressure="0.91"/>
  </stroke>
  <stroke id="280" atlas="0" sx="19" sy="95" w="18" h="17" x="205" y="140" layer="0" colour="#EFEFF4" size="10.76">
    <point x="215.5" y="149.5" pressure="0.91"/>
    <point x="213.08" y="148.33" pressure="0.91"/>
  </stroke>
  <stroke id="281" atlas="0" sx="714" sy="38" w="16" h="18" x="127" y="154" layer="0" colour="#777377" size="10.76">
    <point x="135.5" y="161.5" pressure="0.91"/>
    <point x="134.55" y="164.02" pressure="0.91"/>
  </stroke>
  <stroke id="282" atlas="0" sx="738" sy="0" w="17" h="18" x="153" y="91" layer="0" colour="#CBADA5" size="10.76">
    <point x="162.5" y="98.5" pressure="0.91"/>
    <point x="161.32" y="100.92" pressure="0.91"/>
  </stroke>
  <stroke id="283" atlas="0" sx="1205" sy="113" w="17" h="17" x="158" y="115" layer="0" colour="#181518" size="10.76">
    <point x="165.5" y="122.5" pressure="0.91"/>
    <point x="167.31" y="124.49" pressure="0.91"/>
  </stroke>
  <stroke id="284" atlas="0" sx="1286" sy="131" w="18" h="16" x="146" y="175" layer="0" colour="#200F13" size="10.76">
    <point x="156.5" y="183.5" pressure="0.91"/>
    <point x="154.0" y="182.51" pressure="0.91"/>
  </stroke>
  <stroke id="285" atlas="0" sx="1305" sy="131" w="18" h="16" x="29" y="196" layer="0" colour="#F75342" size="10.76">
    <point x="39.5" y="203.5" pressure="0.91"/>
    <point x="36.89" y="204.16" pressure="0.91"/>
  </stroke>
  <stroke id="286" atlas="0" sx="1223" sy="113" w="17" h="17" x="11" y="164" layer="0" colour="#75140D" size="10.76">
    <point x="18.5" y="171.5" pressure="0.91"/>
    <point x="20.31" y="173.49" pressure="0.91"/>
  </stroke>
  <stroke id="287" atlas="0" sx="731" sy="38" w="16" h="18" x="201" y="196" layer="0" colour="#DB8C30" size="10.76">
    <point x="208.5" y="206.5" pressure="0.91"/>
    <point x="208.54" y="203.81" pressure="0.91"/>
  </stroke>
  <stroke id="288" atlas="0" sx="1324" sy="131" w="18" h="16" x="117" y="62" layer="0" colour="#D9C0A9" size="10.76">
    <point x="127.5" y="70.5" pressure="0.91"/>
    <point x="124.98" y="69.56" pressure="0.91"/>
  </stroke>
  <stroke id="289" atlas="0" sx="748" sy="38" w="16" h="18" x="108" y="125" layer="0" colour="#020201" size="10.76">
    <point x="115.5" y="135.5" pressure="0.91"/>
    <point x="115.92" y="132.84" pressure="0.91"/>
  </stroke>
  <stroke id="290" atlas="0" sx="756" sy="0" w="17" h="18" x="22" y="119" layer="0" colour="#774D4F" size="10.76">
    <point x="31.5" y="129.5" pressure="0.91"/>
    <point x="30.32" y="127.08" pressure="0.91"/>
  </stroke>
  <stroke id="291" atlas="0" sx="774" sy="0" w="17" h="18" x="18" y="221" layer="0" colour="#EB7F85" size="10.76">
    <point x="25.5" y="231.5" pressure="0.91"/>
    <point x="27.26" y="229.47" pressure="0.91"/>
  </stroke>
  <stroke id="292" atlas="0" sx="1343" sy="131" w="18" h="16" x="178" y="0" layer="0" colour="#C1B6B7" size="10.76">
    <point x="185.5" y="7.5" pressure="0.91"/>
    <point x="188.18" y="7.68" pressure="0.91"/>
  </stroke>
  <stroke id="293" atlas="0" sx="765" sy="38" w="16" h="18" x="257" y="32" layer="0" colour="#6F5412" size="10.76">
    <point x="264.5" y="42.5" pressure="0.91"/>
    <point x="264.6" y="39.81" pressure="0.91"/>
  </stroke>
  <stroke id="294" atlas="0" sx="792" sy="0" w="17" h="18" x="176" y="193" layer="0" colour="#A22B24" size="10.76">
    <point x="185.5" y="200.5" pressure="0.91"/>
    <point x="184.34" y="202.93" pressure="0.91"/>
  </stroke>
  <stroke id="295" atlas="0" sx="1362" sy="131" w="18" h="16" x="30" y="177" layer="0" colour="#DF3F4F" size="10.76">
    <point x="40.5" y="184.5" pressure="0.91"/>
    <point x="37.81" y="184.58" pressure="0.91"/>
  </stroke>
  <stroke id="296" atlas="0" sx="1241" sy="113" w="17" h="17" x="63" y="171" layer="0" colour="#BC7534" size="10.76">
    <point x="70.5" y="180.5" pressure="0.91"/>
    <point x="72.43" y="178.63" pressure="0.91"/>
  </stroke>
  <stroke id="297" atlas="0" sx="1381" sy="131" w="18" h="16" x="201" y="74" layer="0" colour="#BAAFA7" size="10.76">
    <point x="211.5" y="82.5" pressure="0.91"/>
    <point x="208.81" y="82.4" pressure="0.91"/>
  </stroke>
  <stroke id="298" atlas="0" sx="1357" sy="166" w="17" h="12" x="40" y="0" layer="0" colour="#949393" size="10.76">
    <point x="49.5" y="1.5" pressure="0.91"/>
    <point x="48.22" y="3.86" pressure="0.91"/>
  </stroke>
  <stroke id="299" atlas="0" sx="1400" sy="131" w="18" h="16" x="118" y="161" layer="0" colour="#200B0C" size="10.76">
    <point x="125.5" y="168.5" pressure="0.91"/>
    <point x="128.02" y="169.43" pressure="0.91"/>
  </stroke>
  <stroke id="300" atlas="0" sx="360" sy="166" w="18" h="15" x="278" y="199" layer="0" colour="#242424" size="10.76">
    <point x="285.5" y="206.5" pressure="0.91"/>
    <point x="288.19" y="206.5" pressure="0.91"/>
  </stroke>
  <stroke id="301" atlas="0" sx="1053" sy="166" w="16" h="14" x="150" y="226" layer="0" colour="#C18B7F" size="10.76">
    <point x="157.5" y="236.5" pressure="0.91"/>
    <point x="158.39" y="233.96" pressure="0.91"/>
  </stroke>
  <stroke id="302" atlas="0" sx="38" sy="95" w="18" h="17" x="255" y="172" layer="0" colour="#000000" size="10.76">
    <point x="262.5" y="181.5" pressure="0.91"/>
    <point x="264.98" y="180.46" pressure="0.91"/>
  </stroke>
  <stroke id="303" atlas="0" sx="1158" sy="166" w="17" h="13" x="141" y="0" layer="0" colour="#CEC6C7" size="10.76">
    <point x="150.5" y="2.5" pressure="0.91"/>
    <point x="149.46" y="4.98" pressure="0.91"/>
  </stroke>
  <stroke id="304" atlas="0" sx="1419" sy="131" w="18" h="16" x="172" y="0" layer="0" colour="#BFB6B6" size="10.76">
    <point x="179.5" y="8.5" pressure="0.91"/>
    <point x="181.52" y="6.72" pressure="0.91"/>
  </stroke>
  <stroke id="305" atlas="0" sx="782" sy="38" w="16" h="18" x="108" y="60" layer="0" colour="#C6B08D" size="10.76">
    <point x="116.5" y="67.5" pressure="0.91"/>
    <point x="115.55" y="70.02" pressure="0.91"/>
  </stroke>
  <stroke id="306" atlas="0" sx="799" sy="38" w="16" h="18" x="224" y="193" layer="0" colour="#2A2521" size="10.76">
    <point x="231.5" y="203.5" pressure="0.91"/>
    <point x="231.58" y="200.81" pressure="0.91"/>
  </stroke>
  <stroke id="307" atlas="0" sx="1259" sy="113" w="17" h="17" x="11" y="0" layer="0" colour="#645D61" size="10.76">
    <point x="20.5" y="6.5" pressure="0.91"/>
    <point x="18.84" y="8.62" pressure="0.91"/>
  </stroke>
  <stroke id="308" atlas="0" sx="1445" sy="166" w="16" h="12" x="168" y="228" layer="0" colour="#B74B27" size="10.76">
    <point x="175.5" y="238.5" pressure="0.91"/>
    <point x="176.14" y="235.89" pressure="0.91"/>
  </stroke>
  <stroke id="309" atlas="0" sx="57" sy="95" w="18" h="17" x="35" y="107" layer="0" colour="#931813" size="10.76">
    <point x="45.5" y="116.5" pressure="0.91"/>
    <point x="43.17" y="115.15" pressure="0.91"/>
  </stroke>
  <stroke id="310" atlas="0" sx="76" sy="95" w="18" h="17" x="145" y="49" layer="0" colour="#D8AB9A" size="10.76">
    <point x="152.5" y="58.5" pressure="0.91"/>
    <point x="154.74" y="57.01" pressure="0.91"/>
  </stroke>
  <stroke id="311" atlas="0" sx="95" sy="95" w="18" h="17" x="20" y="38" layer="0" colour="#251D2C" size="10.76">
    <point x="27.5" y="47.5" pressure="0.91"/>
    <point x="29.92" y="46.33" pressure="0.91"/>
  </stroke>
  <stroke id="312" atlas="0" sx="816" sy="38" w="16" h="18" x="252" y="12" layer="0" colour="#837749" size="10.76">
    <point x="260.5" y="22.5" pressure="0.91"/>
    <point x="259.97" y="19.86" pressure="0.91"/>
  </stroke>
  <stroke id="313" atlas="0" sx="833" sy="38" w="16" h="18" x="242" y="63" layer="0" colour="#9B9998" size="10.76">
    <point x="250.5" y="73.5" pressure="0.91"/>
    <point x="250.03" y="70.85" pressure="0.91"/>
  </stroke>
  <stroke id="314" atlas="0" sx="778" sy="76" w="15" h="18" x="161" y="62" layer="0" colour="#472F25" size="10.76">
    <point x="168.5" y="72.5" pressure="0.91"/>
    <point x="168.5" y="69.81" pressure="0.91"/>
  </stroke>
  <stroke id="315" atlas="0" sx="85" sy="166" w="15" h="16" x="159" y="224" layer="0" colour="#FFEAE1" size="10.76">
    <point x="166.5" y="234.5" pressure="0.91"/>
    <point x="166.49" y="231.81" pressure="0.91"/>
  </stroke>
  <stroke id="316" atlas="0" sx="1438" sy="131" w="18" h="16" x="163" y="126" layer="0" colour="#0B0908" size="10.76">
    <point x="173.5" y="134.5" pressure="0.91"/>
    <point x="170.81" y="134.44" pressure="0.91"/>
  </stroke>
  <stroke id="317" atlas="0" sx="850" sy="38" w="16" h="18" x="266" y="81" layer="0" colour="#998A80" size="10.76">
    <point x="273.5" y="88.5" pressure="0.91"/>
    <point x="273.65" y="91.19" pressure="0.91"/>
  </stroke>
  <stroke id="318" atlas="0" sx="867" sy="38" w="16" h="18" x="111" y="214" layer="0" colour="#8F4A5B" size="10.76">
    <point x="118.5" y="221.5" pressure="0.91"/>
    <point x="119.03" y="224.14" pressure="0.91"/>
  </stroke>
  <stroke id="319" atlas="0" sx="114" sy="95" w="18" h="17" x="83" y="154" layer="0" colour="#9E352D" size="10.76">
    <point x="93.5" y="163.5" pressure="0.91"/>
    <point x="91.25" y="162.03" pressure="0.91"/>
  </stroke>
  <stroke id="320" atlas="0" sx="884" sy="38" w="16" h="18" x="25" y="181" layer="0" colour="#E35751" size="10.76">
    <point x="32.5" y="191.5" pressure="0.91"/>
    <point x="33.41" y="188.97" pressure="0.91"/>
  </stroke>
  <stroke id="321" atlas="0" sx="901" sy="38" w="16" h="18" x="151" y="65" layer="0" colour="#F9E2B5" size="10.76">
    <point x="159.5" y="75.5" pressure="0.91"/>
    <point x="159.28" y="72.82" pressure="0.91"/>
  </stroke>
  <stroke id="322" atlas="0" sx="133" sy="95" w="18" h="17" x="226" y="19" layer="0" colour="#F7EFE6" size="10.76">
    <point x="233.5" y="26.5" pressure="0.91"/>
    <point x="235.59" y="28.19" pressure="0.91"/>
  </stroke>
  <stroke id="323" atlas="0" sx="810" sy="0" w="17" h="18" x="260" y="23" layer="0" colour="#612F18" size="10.76">
    <point x="269.5" y="30.5" pressure="0.91"/>
    <point x="268.43" y="32.97" pressure="0.91"/>
  </stroke>
  <stroke id="324" atlas="0" sx="918" sy="38" w="16" h="18" x="283" y="156" layer="0" colour="#797370" size="10.76">
    <point x="290.5" y="163.5" pressure="0.91"/>
    <point x="291.24" y="166.09" pressure="0.91"/>
  </stroke>
  <stroke id="325" atlas="0" sx="828" sy="0" w="17" h="18" x="203" y="37" layer="0" colour="#ABA19E" size="10.76">
    <point x="210.5" y="47.5" pressure="0.91"/>
    <point x="211.73" y="45.11" pressure="0.91"/>
  </stroke>
  <stroke id="326" atlas="0" sx="1457" sy="131" w="18" h="16" x="216" y="201" layer="0" colour="#CF8A4E" size="10.76">
    <point x="223.5" y="208.5" pressure="0.91"/>
    <point x="226.18" y="208.75" pressure="0.91"/>
  </stroke>
  <stroke id="327" atlas="0" sx="1476" sy="131" w="18" h="16" x="122" y="109" layer="0" colour="#7A6357" size="10.76">
    <point x="129.5" y="116.5" pressure="0.91"/>
    <point x="132.19" y="116.55" pressure="0.91"/>
  </stroke>
  <stroke id="328" atlas="0" sx="152" sy="95" w="18" h="17" x="183" y="103" layer="0" colour="#FFF2EE" size="10.76">
    <point x="193.5" y="112.5" pressure="0.91"/>
    <point x="191.15" y="111.2" pressure="0.91"/>
  </stroke>
  <stroke id="329" atlas="0" sx="379" sy="166" w="18" h="15" x="257" y="225" layer="0" colour="#4C4A3A" size="10.76">
    <point x="264.5" y="232.5" pressure="0.91"/>
    <point x="266.94" y="233.64" pressure="0.91"/>
  </stroke>
  <stroke id="330" atlas="0" sx="850" sy="166" w="16" h="15" x="267" y="0" layer="0" colour="#CBBBB9" size="10.76">
    <point x="274.5" y="4.5" pressure="0.91"/>
    <point x="275.06" y="7.13" pressure="0.91"/>
  </stroke>
  <stroke id="331" atlas="0" sx="1264" sy="166" w="18" h="12" x="99" y="0" layer="0" colour="#CEC3C3" size="10.76">
    <point x="109.5" y="3.5" pressure="0.91"/>
    <point x="107.01" y="4.51" pressure="0.91"/>
  </stroke>
  <stroke id="332" atlas="0" sx="935" sy="38" w="16" h="18" x="17" y="189" layer="0" colour="#CA6B52" size="10.76">
    <point x="25.5" y="196.5" pressure="0.91"/>
    <point x="25.07" y="199.16" pressure="0.91"/>
  </stroke>
  <stroke id="333" atlas="0" sx="952" sy="38" w="16" h="18" x="52" y="99" layer="0" colour="#B5B0B1" size="10.76">
    <point x="60.5" y="106.5" pressure="0.91"/>
    <point x="60.27" y="109.18" pressure="0.91"/>
  </stroke>
  <stroke id="334" atlas="0" sx="969" sy="38" w="16" h="18" x="273" y="57" layer="0" colour="#989694" size="10.76">
    <point x="280.5" y="67.5" pressure="0.91"/>
    <point x="280.84" y="64.83" pressure="0.91"/>
  </stroke>
  <stroke id="335" atlas="0" sx="986" sy="38" w="16" h="18" x="202" y="185" layer="0" colour="#E54B30" size="10.76">
    <point x="209.5" y="195.5" pressure="0.91"/>
    <point x="209.99" y="192.86" pressure="0.91"/>
  </stroke>
  <stroke id="336" atlas="0" sx="846" sy="0" w="17" h="18" x="40" y="161" layer="0" colour="#E56953" size="10.76">
    <point x="49.5" y="171.5" pressure="0.91"/>
    <point x="47.91" y="169.33" pressure="0.91"/>
  </stroke>
  <stroke id="337" atlas="0" sx="171" sy="95" w="18" h="17" x="112" y="202" layer="0" colour="#F5484E" size="10.76">
    <point x="122.5" y="211.5" pressure="0.91"/>
    <point x="120.45" y="209.76" pressure="0.91"/>
  </stroke>
  <stroke id="338" atlas="0" sx="145" sy="166" w="12" h="16" x="0" y="224" layer="0" colour="#DACCD7" size="10.76">
    <point x="1.5" y="233.5" pressure="0.91"/>
    <point x="3.65" y="231.89" pressure="0.91"/>
  </stroke>
  <stroke id="339" atlas="0" sx="398" sy="166" w="18" h="15" x="285" y="191" layer="0" colour="#000000" size="10.76">
    <point x="292.5" y="198.5" pressure="0.91"/>
    <point x="295.19" y="198.5" pressure="0.91"/>
  </stroke>
  <stroke id="340" atlas="0" sx="1495" sy="131" w="18" h="16" x="143" y="35" layer="0" colour="#9F9C61" size="10.76">
    <point x="150.5" y="42.5" pressure="0.91"/>
    <point x="153.18" y="42.7" pressure="0.91"/>
  </stroke>
  <stroke id="341" atlas="0" sx="1558" sy="183" w="16" h="11" x="116" y="229" layer="0" colour="#60538F" size="10.76">
    <point x="123.5" y="239.5" pressure="0.91"/>
    <point x="123.88" y="236.84" pressure="0.91"/>
  </stroke>
  <stroke id="342" atlas="0" sx="1514" sy="131" w="18" h="16" x="36" y="34" layer="0" colour="#978F85" size="10.76">
    <point x="46.5" y="42.5" pressure="0.91"/>
    <point x="43.85" y="42.05" pressure="0.91"/>
  </stroke>
  <stroke id="343" atlas="0" sx="1533" sy="131" w="18" h="16" x="185" y="29" layer="0" colour="#CABFBD" size="10.76">
    <point x="195.5" y="37.5" pressure="0.91"/>
    <point x="192.95" y="36.65" pressure="0.91"/>
  </stroke>
  <stroke id="344" atlas="0" sx="1552" sy="131" w="18" h="16" x="243" y="195" layer="0" colour="#040404" size="10.76">
    <point x="253.5" y="202.5" pressure="0.91"/>
    <point x="250.81" y="202.54" pressure="0.91"/>
  </stroke>
  <stroke id="345" atlas="0" sx="864" sy="0" w="17" h="18" x="249" y="139" layer="0" colour="#6F6C66" size="10.76">
    <point x="256.5" y="149.5" pressure="0.91"/>
    <point x="257.92" y="147.22" pressure="0.91"/>
  </stroke>
  <stroke id="346" atlas="0" sx="1003" sy="38" w="16" h="18" x="28" y="39" layer="0" colour="#312B47" size="10.76">
    <point x="35.5" y="46.5" pressure="0.91"/>
    <point x="36.29" y="49.07" pressure="0.91"/>
  </stroke>
  <stroke id="347" atlas="0" sx="882" sy="0" w="17" h="18" x="129" y="86" layer="0" colour="#FFC8C4" size="10.76">
    <point x="136.5" y="96.5" pressure="0.91"/>
    <point x="138.0" y="94.27" pressure="0.91"/>
  </stroke>
  <stroke id="348" atlas="0" sx="190" sy="95" w="18" h="17" x="39" y="138" layer="0" colour="#883829" size="10.76">
    <point x="49.5" y="145.5" pressure="0.91"/>
    <point x="47.18" y="146.87" pressure="0.91"/>
  </stroke>
  <stroke id="349" atlas="0" sx="1020" sy="38" w="16" h="18" x="114" y="128" layer="0" colour="#000000" size="10.76">
    <point x="122.5" y="135.5" pressure="0.91"/>
    <point x="122.33" y="138.18" pressure="0.91"/>
  </stroke>
  <stroke id="350" atlas="0" sx="417" sy="166" w="18" h="15" x="69" y="0" layer="0" colour="#D4C7C1" size="10.76">
    <point x="79.5" y="5.5" pressure="0.91"/>
    <point x="77.46" y="7.26" pressure="0.91"/>
  </stroke>
  <stroke id="351" atlas="0" sx="794" sy="76" w="15" h="18" x="305" y="92" layer="0" colour="#A6A29B" size="10.76">
    <point x="313.5" y="102.5" pressure="0.91"/>
    <point x="313.08" y="99.84" pressure="0.91"/>
  </stroke>
  <stroke id="352" atlas="0" sx="257" sy="166" w="8" h="16" x="0" y="20" layer="0" colour="#3C2E73" size="10.76">
    <point x="0.5" y="27.5" pressure="0.91"/>
    <point x="0.0" y="27.74" pressure="0.91"/>
  </stroke>
  <stroke id="353" atlas="0" sx="1575" sy="183" w="16" h="11" x="112" y="0" layer="0" colour="#CFC9C4" size="10.76">
    <point x="119.5" y="0.5" pressure="0.91"/>
    <point x="119.68" y="3.18" pressure="0.91"/>
  </stroke>
  <stroke id="354" atlas="0" sx="1037" sy="38" w="16" h="18" x="225" y="222" layer="0" colour="#A9A4A1" size="10.76">
    <point x="232.5" y="229.5" pressure="0.91"/>
    <point x="233.44" y="232.02" pressure="0.91"/>
  </stroke>
  <stroke id="355" atlas="0" sx="209" sy="95" w="18" h="17" x="256" y="126" layer="0" colour="#9D9B9A" size="10.76">
    <point x="263.5" y="133.5" pressure="0.91"/>
    <point x="265.57" y="135.21" pressure="0.91"/>
  </stroke>
  <stroke id="356" atlas="0" sx="228" sy="95" w="18" h="17" x="118" y="216" layer="0" colour="#C55454" size="10.76">
    <point x="125.5" y="223.5" pressure="0.91"/>
    <point x="127.54" y="225.26" pressure="0.91"/>
  </stroke>
  <stroke id="357" atlas="0" sx="247" sy="95" w="18" h="17" x="104" y="25" layer="0" colour="#90875C" size="10.76">
    <point x="111.5" y="32.5" pressure="0.91"/>
    <point x="113.69" y="34.07" pressure="0.91"/>
  </stroke>
  <stroke id="358" atlas="0" sx="900" sy="0" w="17" h="18" x="229" y="158" layer="0" colour="#CCBBBA" size="10.76">
    <point x="238.5" y="165.5" pressure="0.91"/>
    <point x="237.48" y="167.99" pressure="0.91"/>
  </stroke>
  <stroke id="359" atlas="0" sx="266" sy="95" w="18" h="17" x="5" y="153" layer="0" colour="#81141B" size="10.76">
    <point x="12.5" y="160.5" pressure="0.91"/>
    <point x="14.56" y="162.23" pressure="0.91"/>
  </stroke>
  <stroke id="360" atlas="0" sx="1054" sy="38" w="16" h="18" x="221" y="155" layer="0" colour="#BDB2AC" size="10.76">
    <point x="228.5" y="165.5" pressure="0.91"/>
    <point x="228.75" y="162.82" pressure="0.91"/>
  </stroke>
  <stroke id="361" atlas="0" sx="285" sy="95" w="18" h="17" x="170" y="101" layer="0" colour="#E2D8D5" size="10.76">
    <point x="180.5" y="110.5" pressure="0.91"/>
    <point x="178.47" y="108.74" pressure="0.91"/>
  </stroke>
  <stroke id="362" atlas="0" sx="304" sy="95" w="18" h="17" x="99" y="190" layer="0" colour="#EC4041" size="10.76">
    <point x="109.5" y="199.5" pressure="0.91"/>
    <point x="107.38" y="197.84" pressure="0.91"/>
  </stroke>
  <stroke id="363" atlas="0" sx="323" sy="95" w="18" h="17" x="184" y="203" layer="0" colour="#E67E63" size="10.76">
    <point x="194.5" y="212.5" pressure="0.91"/>
    <point x="192.33" y="210.91" pressure="0.91"/>
  </stroke>
  <stroke id="364" atlas="0" sx="1416" sy="183" w="18" h="11" x="266" y="229" layer="0" colour="#666356" size="10.76">
    <point x="273.5" y="236.5" pressure="0.91"/>
    <point x="275.56" y="238.23" pressure="0.91"/>
  </stroke>
  <stroke id="365" atlas="0" sx="342" sy="95" w="18" h="17" x="132" y="165" layer="0" colour="#1E150F" size="10.76">
    <point x="139.5" y="172.5" pressure="0.91"/>
    <point x="141.83" y="173.85" pressure="0.91"/>
  </stroke>
  <stroke id="366" atlas="0" sx="361" sy="95" w="18" h="17" x="230" y="174" layer="0" colour="#0E0906" size="10.76">
    <point x="237.5" y="183.5" pressure="0.91"/>
    <point x="239.57" y="181.79" pressure="0.91"/>
  </stroke>
  <stroke id="367" atlas="0" sx="1277" sy="113" w="17" h="17" x="285" y="122" layer="0" colour="#D4CEC0" size="10.76">
    <point x="292.5" y="131.5" pressure="0.91"/>
    <point x="294.29" y="129.49" pressure="0.91"/>
  </stroke>
  <stroke id="368" atlas="0" sx="1071" sy="38" w="16" h="18" x="226" y="97" layer="0" colour="#EBE1DA" size="10.76">
    <point x="233.5" y="104.5" pressure="0.91"/>
    <point x="233.72" y="107.18" pressure="0.91"/>
  </stroke>
  <stroke id="369" atlas="0" sx="1088" sy="38" w="16" h="18" x="21" y="192" layer="0" colour="#BF4738" size="10.76">
    <point x="28.5" y="202.5" pressure="0.91"/>
    <point x="29.34" y="199.94" pressure="0.91"/>
  </stroke>
  <stroke id="370" atlas="0" sx="1571" sy="131" w="18" h="16" x="265" y="171" layer="0" colour="#1F1B1A" size="10.76">
    <point x="272.5" y="178.5" pressure="0.91"/>
    <point x="275.19" y="178.57" pressure="0.91"/>
  </stroke>
  <stroke id="371" atlas="0" sx="1590" sy="131" w="18" h="16" x="60" y="92" layer="0" colour="#B7B3B1" size="10.76">
    <point x="70.5" y="100.5" pressure="0.91"/>
    <point x="67.81" y="100.41" pressure="0.91"/>
  </stroke>
  <stroke id="372" atlas="0" sx="380" sy="95" w="18" h="17" x="222" y="25" layer="0" colour="#C7BFB4" size="10.76">
    <point x="229.5" y="32.5" pressure="0.91"/>
    <point x="231.64" y="34.12" pressure="0.91"/>
  </stroke>
  <stroke id="373" atlas="0" sx="1609" sy="131" w="18" h="16" x="132" y="181" layer="0" colour="#996640" size="10.76">
    <point x="142.5" y="188.5" pressure="0.91"/>
    <point x="139.97" y="189.4" pressure="0.91"/>
  </stroke>
  <stroke id="374" atlas="0" sx="918" sy="0" w="17" h="18" x="295" y="35" layer="0" colour="#959497" size="10.76">
    <point x="304.5" y="45.5" pressure="0.91"/>
    <point x="303.31" y="43.09" pressure="0.91"/>
  </stroke>
  <stroke id="375" atlas="0" sx="983" sy="76" w="14" h="18" x="0" y="66" layer="0" colour="#342D53" size="10.76">
    <point x="4.5" y="76.5" pressure="0.91"/>
    <point x="5.89" y="74.2" pressure="0.91"/>
  </stroke>
  <stroke id="376" atlas="0" sx="1105" sy="38" w="16" h="18" x="3" y="47" layer="0" colour="#201444" size="10.76">
    <point x="11.5" y="57.5" pressure="0.91"/>
    <point x="11.39" y="54.81" pressure="0.91"/>
  </stroke>
  <stroke id="377" atlas="0" sx="1122" sy="38" w="16" h="18" x="65" y="35" layer="0" colour="#AEA89B" size="10.76">
    <point x="73.5" y="42.5" pressure="0.91"/>
    <point x="72.65" y="45.05" pressure="0.91"/>
  </stroke>
  <stroke id="378" atlas="0" sx="936" sy="0" w="17" h="18" x="215" y="185" layer="0" colour="#CB8C6F" size="10.76">
    <point x="222.5" y="192.5" pressure="0.91"/>
    <point x="223.61" y="194.95" pressure="0.91"/>
  </stroke>
  <stroke id="379" atlas="0" sx="1628" sy="131" w="18" h="16" x="282" y="167" layer="0" colour="#4A4742" size="10.76">
    <point x="289.5" y="175.5" pressure="0.91"/>
    <point x="292.13" y="174.95" pressure="0.91"/>
  </stroke>
  <stroke id="380" atlas="0" sx="399" sy="95" w="18" h="17" x="197" y="44" layer="0" colour="#CEC7BF" size="10.76">
    <point x="204.5" y="51.5" pressure="0.91"/>
    <point x="206.6" y="53.18" pressure="0.91"/>
  </stroke>
  <stroke id="381" atlas="0" sx="954" sy="0" w="17" h="18" x="222" y="212" layer="0" colour="#6F6A5D" size="10.76">
    <point x="231.5" y="219.5" pressure="0.91"/>
    <point x="229.94" y="221.69" pressure="0.91"/>
  </stroke>
  <stroke id="382" atlas="0" sx="1139" sy="38" w="16" h="18" x="195" y="31" layer="0" colour="#F6F0E2" size="10.76">
    <point x="202.5" y="41.5" pressure="0.91"/>
    <point x="203.12" y="38.88" pressure="0.91"/>
  </stroke>
  <stroke id="383" atlas="0" sx="1156" sy="38" w="16" h="18" x="181" y="159" layer="0" colour="#8F3F20" size="10.76">
    <point x="188.5" y="166.5" pressure="0.91"/>
    <point x="189.05" y="169.13" pressure="0.91"/>
  </stroke>
  <stroke id="384" atlas="0" sx="1173" sy="38" w="16" h="18" x="21" y="143" layer="0" colour="#C1B1AA" size="10.76">
    <point x="28.5" y="153.5" pressure="0.91"/>
    <point x="28.78" y="150.82" pressure="0.91"/>
  </stroke>
  <stroke id="385" atlas="0" sx="1190" sy="38" w="16" h="18" x="270" y="87" layer="0" colour="#82817A" size="10.76">
    <point x="277.5" y="94.5" pressure="0.91"/>
    <point x="278.42" y="97.03" pressure="0.91"/>
  </stroke>
  <stroke id="386" atlas="0" sx="1647" sy="131" w="18" h="16" x="117" y="104" layer="0" colour="#BEB590" size="10.76">
    <point x="124.5" y="111.5" pressure="0.91"/>
    <point x="127.18" y="111.77" pressure="0.91"/>
  </stroke>
  <stroke id="387" atlas="0" sx="972" sy="0" w="17" h="18" x="45" y="76" layer="0" colour="#ADA89D" size="10.76">
    <point x="54.5" y="83.5" pressure="0.91"/>
    <point x="53.32" y="85.92" pressure="0.91"/>
  </stroke>
  <stroke id="388" atlas="0" sx="1207" sy="38" w="16" h="18" x="141" y="120" layer="0" colour="#2B1E11" size="10.76">
    <point x="148.5" y="130.5" pressure="0.91"/>
    <point x="149.2" y="127.9" pressure="0.91"/>
  </stroke>
  <stroke id="389" atlas="0" sx="101" sy="166" w="15" h="16" x="305" y="111" layer="0" colour="#D7CBC4" size="10.76">
    <point x="312.5" y="119.5" pressure="0.91"/>
    <point x="315.08" y="118.73" pressure="0.91"/>
  </stroke>
  <stroke id="390" atlas="0" sx="990" sy="0" w="17" h="18" x="185" y="172" layer="0" colour="#B6602F" size="10.76">
    <point x="194.5" y="179.5" pressure="0.91"/>
    <point x="193.15" y="181.83" pressure="0.91"/>
  </stroke>
  <stroke id="391" atlas="0" sx="1224" sy="38" w="16" h="18" x="279" y="109" layer="0" colour="#ACA59D" size="10.76">
    <point x="286.5" y="116.5" pressure="0.91"/>
    <point x="286.78" y="119.18" pressure="0.91"/>
  </stroke>
  <stroke id="392" atlas="0" sx="1241" sy="38" w="16" h="18" x="184" y="152" layer="0" colour="#BC854D" size="10.76">
    <point x="191.5" y="159.5" pressure="0.91"/>
    <point x="191.82" y="162.17" pressure="0.91"/>
  </stroke>
  <stroke id="393" atlas="0" sx="1295" sy="113" w="17" h="17" x="70" y="21" layer="0" colour="#BEB5AB" size="10.76">
    <point x="77.5" y="28.5" pressure="0.91"/>
    <point x="79.44" y="30.37" pressure="0.91"/>
  </stroke>
  <stroke id="394" atlas="0" sx="1258" sy="38" w="16" h="18" x="290" y="27" layer="0" colour="#BFBCBE" size="10.76">
    <point x="298.5" y="37.5" pressure="0.91"/>
    <point x="297.82" y="34.9" pressure="0.91"/>
  </stroke>
  <stroke id="395" atlas="0" sx="418" sy="95" w="18" h="17" x="76" y="80" layer="0" colour="#D5CECC" size="10.76">
    <point x="86.5" y="87.5" pressure="0.91"/>
    <point x="84.35" y="89.12" pressure="0.91"/>
  </stroke>
  <stroke id="396" atlas="0" sx="1275" sy="38" w="16" h="18" x="238" y="79" layer="0" colour="#DBD8DD" size="10.76">
    <point x="246.5" y="89.5" pressure="0.91"/>
    <point x="246.45" y="86.81" pressure="0.91"/>
  </stroke>
  <stroke id="397" atlas="0" sx="1292" sy="38" w="16" h="18" x="255" y="116" layer="0" colour="#DFDCDF" size="10.76">
    <point x="262.5" y="123.5" pressure="0.91"/>
    <point x="262.86" y="126.17" pressure="0.91"/>
  </stroke>
  <stroke id="398" atlas="0" sx="1666" sy="131" w="18" h="16" x="301" y="169" layer="0" colour="#000000" size="10.76">
    <point x="308.5" y="176.5" pressure="0.91"/>
    <point x="311.19" y="176.52" pressure="0.91"/>
  </stroke>
  <stroke id="399" atlas="0" sx="1309" sy="38" w="16" h="18" x="77" y="205" layer="0" colour="#D45740" size="10.76">
    <point x="85.5" y="212.5" pressure="0.91"/>
    <point x="84.91" y="215.12" pressure="0.91"/>
  </stroke>
  <stroke id="400" atlas="0" sx="1326" sy="38" w="16" h="18" x="34" y="39" layer="0" colour="#C4BCB2" size="10.76">
    <point x="41.5" y="46.5" pressure="0.91"/>
    <point x="42.08" y="49.13" pressure="0.91"/>
  </stroke>
  <stroke id="401" atlas="0" sx="1008" sy="0" w="17" h="18" x="92" y="197" layer="0" colour="#FF7459" size="10.76">
    <point x="101.5" y="207.5" pressure="0.91"/>
    <point x="99.72" y="205.48" pressure="0.91"/>
  </stroke>
  <stroke id="402" atlas="0" sx="1026" sy="0" w="17" h="18" x="269" y="40" layer="0" colour="#E4E0E0" size="10.76">
    <point x="276.5" y="47.5" pressure="0.91"/>
    <point x="277.88" y="49.81" pressure="0.91"/>
  </stroke>
  <stroke id="403" atlas="0" sx="1685" sy="131" w="18" h="16" x="238" y="200" layer="0" colour="#0B0B0B" size="10.76">
    <point x="248.5" y="207.5" pressure="0.91"/>
    <point x="245.81" y="207.58" pressure="0.91"/>
  </stroke>
  <stroke id="404" atlas="0" sx="437" sy="95" w="18" h="17" x="91" y="21" layer="0" colour="#AFA89E" size="10.76">
    <point x="98.5" y="30.5" pressure="0.91"/>
    <point x="100.68" y="28.93" pressure="0.91"/>
  </stroke>
  <stroke id="405" atlas="0" sx="1044" sy="0" w="17" h="18" x="95" y="153" layer="0" colour="#543225" size="10.76">
    <point x="104.5" y="163.5" pressure="0.91"/>
    <point x="102.72" y="161.48" pressure="0.91"/>
  </stroke>
  <stroke id="406" atlas="0" sx="1343" sy="38" w="16" h="18" x="159" y="150" layer="0" colour="#575356" size="10.76">
    <point x="167.5" y="157.5" pressure="0.91"/>
    <point x="166.99" y="160.14" pressure="0.91"/>
  </stroke>
  <stroke id="407" atlas="0" sx="1704" sy="131" w="18" h="16" x="142" y="168" layer="0" colour="#653944" size="10.76">
    <point x="149.5" y="175.5" pressure="0.91"/>
    <point x="152.19" y="175.53" pressure="0.91"/>
  </stroke>
  <stroke id="408" atlas="0" sx="1062" sy="0" w="17" h="18" x="5" y="97" layer="0" colour="#B49694" size="10.76">
    <point x="14.5" y="107.5" pressure="0.91"/>
    <point x="13.21" y="105.14" pressure="0.91"/>
  </stroke>
  <stroke id="409" atlas="0" sx="1313" sy="113" w="17" h="17" x="146" y="17" layer="0" colour="#B19463" size="10.76">
    <point x="155.5" y="26.5" pressure="0.91"/>
    <point x="153.69" y="24.51" pressure="0.91"/>
  </stroke>
  <stroke id="410" atlas="0" sx="1080" sy="0" w="17" h="18" x="271" y="97" layer="0" colour="#918E88" size="10.76">
    <point x="278.5" y="104.5" pressure="0.91"/>
    <point x="280.0" y="106.74" pressure="0.91"/>
  </stroke>
  <stroke id="411" atlas="0" sx="1098" sy="0" w="17" h="18" x="17" y="112" layer="0" colour="#9A7C6F" size="10.76">
    <point x="26.5" y="122.5" pressure="0.91"/>
    <point x="25.14" y="120.18" pressure="0.91"/>
  </stroke>
  <stroke id="412" atlas="0" sx="1360" sy="38" w="16" h="18" x="30" y="108" layer="0" colour="#5E0913" size="10.76">
    <point x="37.5" y="115.5" pressure="0.91"/>
    <point x="37.63" y="118.19" pressure="0.91"/>
  </stroke>
  <stroke id="413" atlas="0" sx="1331" sy="113" w="17" h="17" x="211" y="81" layer="0" colour="#FFF5E6" size="10.76">
    <point x="220.5" y="90.5" pressure="0.91"/>
    <point x="218.49" y="88.72" pressure="0.91"/>
  </stroke>
  <stroke id="414" atlas="0" sx="456" sy="95" w="18" h="17" x="82" y="223" layer="0" colour="#604D78" size="10.76">
    <point x="92.5" y="230.5" pressure="0.91"/>
    <point x="90.19" y="231.88" pressure="0.91"/>
  </stroke>
  <stroke id="415" atlas="0" sx="1377" sy="38" w="16" h="18" x="234" y="187" layer="0" colour="#050505" size="10.76">
    <point x="241.5" y="197.5" pressure="0.91"/>
    <point x="242.36" y="194.95" pressure="0.91"/>
  </stroke>
  <stroke id="416" atlas="0" sx="998" sy="76" w="14" h="18" x="0" y="180" layer="0" colour="#844129" size="10.76">
    <point x="6.5" y="190.5" pressure="0.91"/>
    <point x="5.08" y="188.22" pressure="0.91"/>
  </stroke>
  <stroke id="417" atlas="0" sx="1394" sy="38" w="16" h="18" x="227" y="105" layer="0" colour="#EFE7E7" size="10.76">
    <point x="235.5" y="112.5" pressure="0.91"/>
    <point x="235.28" y="115.18" pressure="0.91"/>
  </stroke>
  <stroke id="418" atlas="0" sx="1723" sy="131" w="18" h="16" x="146" y="81" layer="0" colour="#C5B788" size="10.76">
    <point x="156.5" y="89.5" pressure="0.91"/>
    <point x="153.97" y="88.59" pressure="0.91"/>
  </stroke>
  <stroke id="419" atlas="0" sx="1411" sy="38" w="16" h="18" x="210" y="33" layer="0" colour="#D5C9C2" size="10.76">
    <point x="217.5" y="43.5" pressure="0.91"/>
    <point x="218.48" y="41.0" pressure="0.91"/>
  </stroke>
  <stroke id="420" atlas="0" sx="1428" sy="38" w="16" h="18" x="276" y="144" layer="0" colour="#7E7570" size="10.76">
    <point x="283.5" y="151.5" pressure="0.91"/>
    <point x="283.59" y="154.19" pressure="0.91"/>
  </stroke>
  <stroke id="421" atlas="0" sx="1445" sy="38" w="16" h="18" x="4" y="116" layer="0" colour="#A29293" size="10.76">
    <point x="12.5" y="126.5" pressure="0.91"/>
    <point x="12.4" y="123.81" pressure="0.91"/>
  </stroke>
  <stroke id="422" atlas="0" sx="1116" sy="0" w="17" h="18" x="102" y="156" layer="0" colour="#3E1E1D" size="10.76">
    <point x="111.5" y="166.5" pressure="0.91"/>
    <point x="110.34" y="164.07" pressure="0.91"/>
  </stroke>
  <stroke id="423" atlas="0" sx="1462" sy="38" w="16" h="18" x="279" y="80" layer="0" colour="#DDDACE" size="10.76">
    <point x="287.5" y="87.5" pressure="0.91"/>
    <point x="287.37" y="90.19" pressure="0.91"/>
  </stroke>
  <stroke id="424" atlas="0" sx="1349" sy="113" w="17" h="17" x="131" y="52" layer="0" colour="#DAB8AB" size="10.76">
    <point x="138.5" y="59.5" pressure="0.91"/>
    <point x="140.44" y="61.36" pressure="0.91"/>
  </stroke>
  <stroke id="425" atlas="0" sx="1479" sy="38" w="16" h="18" x="137" y="214" layer="0" colour="#D18227" size="10.76">
    <point x="145.5" y="221.5" pressure="0.91"/>
    <point x="145.38" y="224.19" pressure="0.91"/>
  </stroke>
  <stroke id="426" atlas="0" sx="1742" sy="131" w="18" h="16" x="30" y="158" layer="0" colour="#D18E4E" size="10.76">
    <point x="40.5" y="165.5" pressure="0.91"/>
    <point x="37.94" y="166.32" pressure="0.91"/>
  </stroke>
  <stroke id="427" atlas="0" sx="1496" sy="38" w="16" h="18" x="269" y="65" layer="0" colour="#ADABA9" size="10.76">
    <point x="276.5" y="72.5" pressure="0.91"/>
    <point x="277.38" y="75.04" pressure="0.91"/>
  </stroke>
  <stroke id="428" atlas="0" sx="1134" sy="0" w="17" h="18" x="125" y="10" layer="0" colour="#7F684E" size="10.76">
    <point x="132.5" y="17.5" pressure="0.91"/>
    <point x="133.84" y="19.83" pressure="0.91"/>
  </stroke>
  <stroke id="429" atlas="0" sx="1513" sy="38" w="16" h="18" x="189" y="98" layer="0" colour="#B8B1AB" size="10.76">
    <point x="197.5" y="108.5" pressure="0.91"/>
    <point x="197.2" y="105.83" pressure="0.91"/>
  </stroke>
  <stroke id="430" atlas="0" sx="1152" sy="0" w="17" h="18" x="190" y="4" layer="0" colour="#D6CBC5" size="10.76">
    <point x="199.5" y="14.5" pressure="0.91"/>
    <point x="198.38" y="12.06" pressure="0.91"/>
  </stroke>
  <stroke id="431" atlas="0" sx="436" sy="166" w="18" h="15" x="75" y="54" layer="0" colour="#D8CBC8" size="10.76">
    <point x="85.5" y="61.5" pressure="0.91"/>
    <point x="82.81" y="61.51" pressure="0.91"/>
  </stroke>
  <stroke id="432" atlas="0" sx="1530" sy="38" w="16" h="18" x="263" y="66" layer="0" colour="#7C5D4B" size="10.76">
    <point x="270.5" y="73.5" pressure="0.91"/>
    <point x="270.67" y="76.18" pressure="0.91"/>
  </stroke>
  <stroke id="433" atlas="0" sx="1367" sy="113" w="17" h="17" x="53" y="194" layer="0" colour="#F48947" size="10.76">
    <point x="60.5" y="201.5" pressure="0.91"/>
    <point x="62.42" y="203.38" pressure="0.91"/>
  </stroke>
  <stroke id="434" atlas="0" sx="1547" sy="38" w="16" h="18" x="268" y="140" layer="0" colour="#76736D" size="10.76">
    <point x="275.5" y="150.5" pressure="0.91"/>
    <point x="276.35" y="147.95" pressure="0.91"/>
  </stroke>
  <stroke id="435" atlas="0" sx="1265" sy="196" w="18" h="10" x="69" y="230" layer="0" colour="#BC4125" size="10.76">
    <point x="76.5" y="237.5" pressure="0.91"/>
    <point x="79.18" y="237.77" pressure="0.91"/>
  </stroke>
  <stroke id="436" atlas="0" sx="998" sy="166" w="18" h="14" x="231" y="226" layer="0" colour="#4C4C3E" size="10.76">
    <point x="238.5" y="234.5" pressure="0.91"/>
    <point x="241.18" y="234.26" pressure="0.91"/>
  </stroke>
  <stroke id="437" atlas="0" sx="475" sy="95" w="18" h="17" x="110" y="155" layer="0" colour="#5C3F3F" size="10.76">
    <point x="117.5" y="162.5" pressure="0.91"/>
    <point x="119.82" y="163.86" pressure="0.91"/>
  </stroke>
  <stroke id="438" atlas="0" sx="494" sy="95" w="18" h="17" x="75" y="18" layer="0" colour="#C3BBB3" size="10.76">
    <point x="82.5" y="25.5" pressure="0.91"/>
    <point x="84.75" y="26.98" pressure="0.91"/>
  </stroke>
  <stroke id="439" atlas="0" sx="513" sy="95" w="18" h="17" x="120" y="47" layer="0" colour="#F2D6B6" size="10.76">
    <point x="130.5" y="54.5" pressure="0.91"/>
    <point x="128.44" y="56.23" pressure="0.91"/>
  </stroke>
  <stroke id="440" atlas="0" sx="1564" sy="38" w="16" h="18" x="82" y="47" layer="0" colour="#9F9A92" size="10.76">
    <point x="90.5" y="57.5" pressure="0.91"/>
    <point x="89.61" y="54.96" pressure="0.91"/>
  </stroke>
  <stroke id="441" atlas="0" sx="1761" sy="131" w="18" h="16" x="237" y="208" layer="0" colour="#83817E" size="10.76">
    <point x="247.5" y="215.5" pressure="0.91"/>
    <point x="244.81" y="215.66" pressure="0.91"/>
  </stroke>
  <stroke id="442" atlas="0" sx="1581" sy="38" w="16" h="18" x="16" y="89" layer="0" colour="#810C39" size="10.76">
    <point x="24.5" y="99.5" pressure="0.91"/>
    <point x="23.55" y="96.98" pressure="0.91"/>
  </stroke>
  <stroke id="443" atlas="0" sx="1598" sy="38" w="16" h="18" x="193" y="206" layer="0" colour="#A55249" size="10.76">
    <point x="200.5" y="213.5" pressure="0.91"/>
    <point x="200.86" y="216.17" pressure="0.91"/>
  </stroke>
  <stroke id="444" atlas="0" sx="1615" sy="38" w="16" h="18" x="201" y="143" layer="0" colour="#EFEBEE" size="10.76">
    <point x="209.5" y="150.5" pressure="0.91"/>
    <point x="209.35" y="153.19" pressure="0.91"/>
  </stroke>
  <stroke id="445" atlas="0" sx="532" sy="95" w="18" h="17" x="171" y="138" layer="0" colour="#342E2F" size="10.76">
    <point x="181.5" y="145.5" pressure="0.91"/>
    <point x="179.21" y="146.91" pressure="0.91"/>
  </stroke>
  <stroke id="446" atlas="0" sx="1780" sy="131" w="18" h="16" x="158" y="9" layer="0" colour="#A58A80" size="10.76">
    <point x="165.5" y="16.5" pressure="0.91"/>
    <point x="168.01" y="17.46" pressure="0.91"/>
  </stroke>
  <stroke id="447" atlas="0" sx="1799" sy="131" w="18" h="16" x="93" y="171" layer="0" colour="#A63E29" size="10.76">
    <point x="103.5" y="179.5" pressure="0.91"/>
    <point x="100.92" y="178.73" pressure="0.91"/>
  </stroke>
  <stroke id="448" atlas="0" sx="1632" sy="38" w="16" h="18" x="113" y="49" layer="0" colour="#DBB29E" size="10.76">
    <point x="120.5" y="56.5" pressure="0.91"/>
    <point x="121.36" y="59.05" pressure="0.91"/>
  </stroke>
  <stroke id="449" atlas="0" sx="1818" sy="131" w="18" h="16" x="121" y="37" layer="0" colour="#897043" size="10.76">
    <point x="131.5" y="44.5" pressure="0.91"/>
    <point x="128.81" y="44.52" pressure="0.91"/>
  </stroke>
  <stroke id="450" atlas="0" sx="810" sy="76" w="15" h="18" x="0" y="61" layer="0" colour="#3D2E77" size="10.76">
    <point x="7.5" y="71.5" pressure="0.91"/>
    <point x="7.18" y="68.83" pressure="0.91"/>
  </stroke>
  <stroke id="451" atlas="0" sx="1170" sy="0" w="17" h="18" x="80" y="146" layer="0" colour="#592326" size="10.76">
    <point x="89.5" y="156.5" pressure="0.91"/>
    <point x="87.85" y="154.37" pressure="0.91"/>
  </stroke>
  <stroke id="452" atlas="0" sx="455" sy="166" w="18" h="15" x="9" y="76" layer="0" colour="#680D0B" size="10.76">
    <point x="19.5" y="83.5" pressure="0.91"/>
    <point x="16.81" y="83.51" pressure="0.91"/>
  </stroke>
  <stroke id="453" atlas="0" sx="551" sy="95" w="18" h="17" x="90" y="147" layer="0" colour="#5B4537" size="10.76">
    <point x="97.5" y="154.5" pressure="0.91"/>
    <point x="99.81" y="155.87" pressure="0.91"/>
  </stroke>
  <stroke id="454" atlas="0" sx="1188" sy="0" w="17" h="18" x="167" y="193" layer="0" colour="#A2201A" size="10.76">
    <point x="176.5" y="203.5" pressure="0.91"/>
    <point x="174.82" y="201.4" pressure="0.91"/>
  </stroke>
  <stroke id="455" atlas="0" sx="570" sy="95" w="18" h="17" x="252" y="215" layer="0" colour="#E9E8E5" size="10.76">
    <point x="259.5" y="222.5" pressure="0.91"/>
    <point x="261.96" y="223.58" pressure="0.91"/>
  </stroke>
  <stroke id="456" atlas="0" sx="1837" sy="131" w="18" h="16" x="75" y="176" layer="0" colour="#E0663F" size="10.76">
    <point x="82.5" y="184.5" pressure="0.91"/>
    <point x="85.09" y="183.76" pressure="0.91"/>
  </stroke>
  <stroke id="457" atlas="0" sx="1649" sy="38" w="16" h="18" x="252" y="72" layer="0" colour="#000000" size="10.76">
    <point x="259.5" y="82.5" pressure="0.91"/>
    <point x="259.98" y="79.85" pressure="0.91"/>
  </stroke>
  <stroke id="458" atlas="0" sx="1206" sy="0" w="17" h="18" x="66" y="101" layer="0" colour="#C9C6CC" size="10.76">
    <point x="73.5" y="111.5" pressure="0.91"/>
    <point x="75.14" y="109.37" pressure="0.91"/>
  </stroke>
  <stroke id="459" atlas="0" sx="1666" sy="38" w="16" h="18" x="20" y="66" layer="0" colour="#7B565A" size="10.76">
    <point x="27.5" y="73.5" pressure="0.91"/>
    <point x="27.79" y="76.17" pressure="0.91"/>
  </stroke>
  <stroke id="460" atlas="0" sx="1683" sy="38" w="16" h="18" x="60" y="142" layer="0" colour="#D75353" size="10.76">
    <point x="67.5" y="152.5" pressure="0.91"/>
    <point x="67.87" y="149.84" pressure="0.91"/>
  </stroke>
  <stroke id="461" atlas="0" sx="1224" sy="0" w="17" h="18" x="44" y="176" layer="0" colour="#E07849" size="10.76">
    <point x="51.5" y="183.5" pressure="0.91"/>
    <point x="53.22" y="185.57" pressure="0.91"/>
  </stroke>
  <stroke id="462" atlas="0" sx="1856" sy="131" w="18" h="16" x="252" y="39" layer="0" colour="#7F7618" size="10.76">
    <point x="259.5" y="47.5" pressure="0.91"/>
    <point x="262.04" y="46.61" pressure="0.91"/>
  </stroke>
  <stroke id="463" atlas="0" sx="1700" sy="38" w="16" h="18" x="51" y="31" layer="0" colour="#C3BCAB" size="10.76">
    <point x="59.5" y="38.5" pressure="0.91"/>
    <point x="58.55" y="41.02" pressure="0.91"/>
  </stroke>
  <stroke id="464" atlas="0" sx="589" sy="95" w="18" h="17" x="213" y="118" layer="0" colour="#DCD1D1" size="10.76">
    <point x="223.5" y="125.5" pressure="0.91"/>
    <point x="221.23" y="126.94" pressure="0.91"/>
  </stroke>
  <stroke id="465" atlas="0" sx="1242" sy="0" w="17" h="18" x="136" y="191" layer="0" colour="#A16520" size="10.76">
    <point x="145.5" y="201.5" pressure="0.91"/>
    <point x="144.3" y="199.09" pressure="0.91"/>
  </stroke>
  <stroke id="466" atlas="0" sx="71" sy="131" w="14" h="17" x="0" y="91" layer="0" colour="#D4C5CB" size="10.76">
    <point x="6.5" y="100.5" pressure="0.91"/>
    <point x="4.31" y="98.93" pressure="0.91"/>
  </stroke>
  <stroke id="467" atlas="0" sx="1260" sy="0" w="17" h="18" x="263" y="136" layer="0" colour="#8B898E" size="10.76">
    <point x="272.5" y="143.5" pressure="0.91"/>
    <point x="271.0" y="145.73" pressure="0.91"/>
  </stroke>
  <stroke id="468" atlas="0" sx="1278" sy="0" w="17" h="18" x="234" y="33" layer="0" colour="#D4CFD0" size="10.76">
    <point x="241.5" y="43.5" pressure="0.91"/>
    <point x="242.52" y="41.01" pressure="0.91"/>
  </stroke>
  <stroke id="469" atlas="0" sx="1717" sy="38" w="16" h="18" x="41" y="219" layer="0" colour="#CD453E" size="10.76">
    <point x="48.5" y="229.5" pressure="0.91"/>
    <point x="49.48" y="227.0" pressure="0.91"/>
  </stroke>
  <stroke id="470" atlas="0" sx="1734" sy="38" w="16" h="18" x="233" y="97" layer="0" colour="#FCF9FF" size="10.76">
    <point x="240.5" y="104.5" pressure="0.91"/>
    <point x="240.8" y="107.17" pressure="0.91"/>
  </stroke>
  <stroke id="471" atlas="0" sx="1751" sy="38" w="16" h="18" x="226" y="81" layer="0" colour="#EFE5E2" size="10.76">
    <point x="234.5" y="88.5" pressure="0.91"/>
    <point x="234.17" y="91.17" pressure="0.91"/>
  </stroke>
  <stroke id="472" atlas="0" sx="608" sy="95" w="18" h="17" x="109" y="21" layer="0" colour="#735E46" size="10.76">
    <point x="119.5" y="30.5" pressure="0.91"/>
    <point x="117.3" y="28.95" pressure="0.91"/>
  </stroke>
  <stroke id="473" atlas="0" sx="1296" sy="0" w="17" h="18" x="30" y="72" layer="0" colour="#AE9897" size="10.76">
    <point x="37.5" y="79.5" pressure="0.91"/>
    <point x="38.97" y="81.75" pressure="0.91"/>
  </stroke>
  <stroke id="474" atlas="0" sx="1768" sy="38" w="16" h="18" x="97" y="131" layer="0" colour="#868484" size="10.76">
    <point x="105.5" y="141.5" pressure="0.91"/>
    <point x="105.19" y="138.83" pressure="0.91"/>
  </stroke>
  <stroke id="475" atlas="0" sx="266" sy="166" w="8" h="16" x="312" y="136" layer="0" colour="#8D8580" size="10.76">
    <point x="319.5" y="144.5" pressure="0.91"/>
    <point x="319.99" y="143.89" pressure="0.91"/>
  </stroke>
  <stroke id="476" atlas="0" sx="474" sy="166" w="18" h="15" x="282" y="203" layer="0" colour="#000000" size="10.76">
    <point x="289.5" y="210.5" pressure="0.91"/>
    <point x="292.19" y="210.5" pressure="0.91"/>
  </stroke>
  <stroke id="477" atlas="0" sx="1314" sy="0" w="17" h="18" x="58" y="116" layer="0" colour="#F6ECEF" size="10.76">
    <point x="65.5" y="126.5" pressure="0.91"/>
    <point x="66.9" y="124.2" pressure="0.91"/>
  </stroke>
  <stroke id="478" atlas="0" sx="1875" sy="131" w="18" h="16" x="107" y="83" layer="0" colour="#9A8D80" size="10.76">
    <point x="114.5" y="90.5" pressure="0.91"/>
    <point x="117.19" y="90.56" pressure="0.91"/>
  </stroke>
  <stroke id="479" atlas="0" sx="1894" sy="131" w="18" h="16" x="184" y="61" layer="0" colour="#D9C3C2" size="10.76">
    <point x="194.5" y="69.5" pressure="0.91"/>
    <point x="191.93" y="68.7" pressure="0.91"/>
  </stroke>
  <stroke id="480" atlas="0" sx="1332" sy="0" w="17" h="18" x="239" y="37" layer="0" colour="#726E60" size="10.76">
    <point x="246.5" y="47.5" pressure="0.91"/>
    <point x="247.83" y="45.16" pressure="0.91"/>
  </stroke>
  <stroke id="481" atlas="0" sx="1913" sy="131" w="18" h="16" x="121" y="152" layer="0" colour="#969093" size="10.76">
    <point x="128.5" y="160.5" pressure="0.91"/>
    <point x="131.15" y="160.06" pressure="0.91"/>
  </stroke>
  <stroke id="482" atlas="0" sx="826" sy="76" w="15" h="18" x="239" y="105" layer="0" colour="#D9D6DD" size="10.76">
    <point x="246.5" y="115.5" pressure="0.91"/>
    <point x="246.5" y="112.81" pressure="0.91"/>
  </stroke>
  <stroke id="483" atlas="0" sx="1350" sy="0" w="17" h="18" x="28" y="79" layer="0" colour="#88544D" size="10.76">
    <point x="35.5" y="86.5" pressure="0.91"/>
    <point x="37.04" y="88.71" pressure="0.91"/>
  </stroke>
  <stroke id="484" atlas="0" sx="1932" sy="131" w="18" h="16" x="130" y="4" layer="0" colour="#CBB0A3" size="10.76">
    <point x="137.5" y="11.5" pressure="0.91"/>
    <point x="140.19" y="11.54" pressure="0.91"/>
  </stroke>
  <stroke id="485" atlas="0" sx="1368" sy="0" w="17" h="18" x="221" y="113" layer="0" colour="#C4BDBF" size="10.76">
    <point x="230.5" y="120.5" pressure="0.91"/>
    <point x="228.88" y="122.65" pressure="0.91"/>
  </stroke>
  <stroke id="486" atlas="0" sx="1785" sy="38" w="16" h="18" x="292" y="15" layer="0" colour="#BEBAB5" size="10.76">
    <point x="300.5" y="25.5" pressure="0.91"/>
    <point x="299.78" y="22.91" pressure="0.91"/>
  </stroke>
  <stroke id="487" atlas="0" sx="1802" sy="38" w="16" h="18" x="181" y="136" layer="0" colour="#BEAAAA" size="10.76">
    <point x="188.5" y="143.5" pressure="0.91"/>
    <point x="189.44" y="146.02" pressure="0.91"/>
  </stroke>
  <stroke id="488" atlas="0" sx="1819" sy="38" w="16" h="18" x="37" y="44" layer="0" colour="#D2CABE" size="10.76">
    <point x="44.5" y="51.5" pressure="0.91"/>
    <point x="44.95" y="54.15" pressure="0.91"/>
  </stroke>
  <stroke id="489" atlas="0" sx="1836" sy="38" w="16" h="18" x="10" y="174" layer="0" colour="#3C061C" size="10.76">
    <point x="18.5" y="181.5" pressure="0.91"/>
    <point x="17.6" y="184.03" pressure="0.91"/>
  </stroke>
  <stroke id="490" atlas="0" sx="1386" sy="0" w="17" h="18" x="34" y="11" layer="0" colour="#DDD3CA" size="10.76">
    <point x="43.5" y="21.5" pressure="0.91"/>
    <point x="42.04" y="19.24" pressure="0.91"/>
  </stroke>
  <stroke id="491" atlas="0" sx="1853" sy="38" w="16" h="18" x="70" y="214" layer="0" colour="#A72627" size="10.76">
    <point x="78.5" y="221.5" pressure="0.91"/>
    <point x="78.24" y="224.18" pressure="0.91"/>
  </stroke>
  <stroke id="492" atlas="0" sx="1593" sy="196" w="16" h="8" x="60" y="0" layer="0" colour="#ADA8A6" size="10.76">
    <point x="68.5" y="0.5" pressure="0.91"/>
    <point x="68.41" y="0.0" pressure="0.91"/>
  </stroke>
  <stroke id="493" atlas="0" sx="1404" sy="0" w="17" h="18" x="156" y="54" layer="0" colour="#614536" size="10.76">
    <point x="165.5" y="64.5" pressure="0.91"/>
    <point x="164.44" y="62.03" pressure="0.91"/>
  </stroke>
  <stroke id="494" atlas="0" sx="1870" sy="38" w="16" h="18" x="20" y="81" layer="0" colour="#47061C" size="10.76">
    <point x="27.5" y="88.5" pressure="0.91"/>
    <point x="28.38" y="91.04" pressure="0.91"/>
  </stroke>
  <stroke id="495" atlas="0" sx="627" sy="95" w="18" h="17" x="150" y="37" layer="0" colour="#886342" size="10.76">
    <point x="157.5" y="46.5" pressure="0.91"/>
    <point x="159.85" y="45.19" pressure="0.91"/>
  </stroke>
  <stroke id="496" atlas="0" sx="1385" sy="113" w="17" h="17" x="152" y="46" layer="0" colour="#4F3C27" size="10.76">
    <point x="161.5" y="55.5" pressure="0.91"/>
    <point x="159.5" y="53.7" pressure="0.91"/>
  </stroke>
  <stroke id="497" atlas="0" sx="1951" sy="131" w="18" h="16" x="99" y="150" layer="0" colour="#2F2224" size="10.76">
    <point x="106.5" y="157.5" pressure="0.91"/>
    <point x="109.07" y="158.31" pressure="0.91"/>
  </stroke>
  <stroke id="498" atlas="0" sx="1887" sy="38" w="16" h="18" x="177" y="140" layer="0" colour="#554A4F" size="10.76">
    <point x="185.5" y="150.5" pressure="0.91"/>
    <point x="184.72" y="147.93" pressure="0.91"/>
  </stroke>
  <stroke id="499" atlas="0" sx="1176" sy="166" w="17" h="13" x="198" y="227" layer="0" colour="#100605" size="10.76">
    <point x="205.5" y="237.5" pressure="0.91"/>
    <point x="206.91" y="235.21" pressure="0.91"/>
  </stroke>
  <stroke id="500" atlas="0" sx="778" sy="166" w="17" h="15" x="234" y="0" layer="0" colour="#B3AAA5" size="10.76">
    <point x="243.5" y="7.5" pressure="0.91"/>
    <point x="241.81" y="5.41" pressure="0.91"/>
  </stroke>
  <stroke id="501" atlas="0" sx="1904" sy="38" w="16" h="18" x="276" y="93" layer="0" colour="#C7BCB7" size="10.76">
    <point x="283.5" y="100.5" pressure="0.91"/>
    <point x="283.55" y="103.19" pressure="0.91"/>
  </stroke>
  <stroke id="502" atlas="0" sx="1422" sy="0" w="17" h="18" x="7" y="146" layer="0" colour="#7B4848" size="10.76">
    <point x="14.5" y="153.5" pressure="0.91"/>
    <point x="16.2" y="155.59" pressure="0.91"/>
  </stroke>
  <stroke id="503" atlas="0" sx="1921" sy="38" w="16" h="18" x="161" y="210" layer="0" colour="#B58E68" size="10.76">
    <point x="169.5" y="220.5" pressure="0.91"/>
    <point x="168.54" y="217.99" pressure="0.91"/>
  </stroke>
  <stroke id="504" atlas="0" sx="1557" sy="196" w="18" h="8" x="207" y="232" layer="0" colour="#000000" size="10.76">
    <point x="214.5" y="239.5" pressure="0.91"/>
    <point x="217.03" y="239.99" pressure="0.91"/>
  </stroke>
  <stroke id="505" atlas="0" sx="646" sy="95" w="18" h="17" x="11" y="29" layer="0" colour="#655F61" size="10.76">
    <point x="21.5" y="36.5" pressure="0.91"/>
    <point x="19.19" y="37.88" pressure="0.91"/>
  </stroke>
  <stroke id="506" atlas="0" sx="989" sy="166" w="8" h="15" x="312" y="201" layer="0" colour="#080808" size="10.76">
    <point x="319.5" y="208.5" pressure="0.91"/>
    <point x="319.99" y="208.5" pressure="0.91"/>
  </stroke>
  <stroke id="507" atlas="0" sx="1970" sy="131" w="18" h="16" x="185" y="80" layer="0" colour="#D4CCC2" size="10.76">
    <point x="195.5" y="87.5" pressure="0.91"/>
    <point x="192.82" y="87.7" pressure="0.91"/>
  </stroke>
  <stroke id="508" atlas="0" sx="665" sy="95" w="18" h="17" x="160" y="194" layer="0" colour="#F9934F" size="10.76">
    <point x="167.5" y="201.5" pressure="0.91"/>
    <point x="169.8" y="202.9" pressure="0.91"/>
  </stroke>
  <stroke id="509" atlas="0" sx="1989" sy="131" w="18" h="16" x="152" y="200" layer="0" colour="#C79D74" size="10.76">
    <point x="162.5" y="208.5" pressure="0.91"/>
    <point x="159.98" y="207.56" pressure="0.91"/>
  </stroke>
  <stroke id="510" atlas="0" sx="2008" sy="131" w="18" h="16" x="240" y="214" layer="0" colour="#F1EEED" size="10.76">
    <point x="247.5" y="221.5" pressure="0.91"/>
    <point x="250.08" y="222.25" pressure="0.91"/>
  </stroke>
  <stroke id="511" atlas="0" sx="1938" sy="38" w="16" h="18" x="63" y="17" layer="0" colour="#CFC1BB" size="10.76">
    <point x="70.5" y="24.5" pressure="0.91"/>
    <point x="71.13" y="27.11" pressure="0.91"/>
  </stroke>
  <stroke id="512" atlas="0" sx="1955" sy="38" w="16" h="18" x="112" y="28" layer="0" colour="#B28A67" size="10.76">
    <point x="120.5" y="38.5" pressure="0.91"/>
    <point x="119.93" y="35.87" pressure="0.91"/>
  </stroke>
  <stroke id="513" atlas="0" sx="2027" sy="131" w="18" h="16" x="85" y="64" layer="0" colour="#C1B5B6" size="10.76">
    <point x="95.5" y="72.5" pressure="0.91"/>
    <point x="92.88" y="71.9" pressure="0.91"/>
  </stroke>
  <stroke id="514" atlas="0" sx="240" sy="131" w="10" h="17" x="0" y="86" layer="0" colour="#644777" size="10.76">
    <point x="2.5" y="93.5" pressure="0.91"/>
    <point x="0.18" y="94.87" pressure="0.91"/>
  </stroke>
  <stroke id="515" atlas="0" sx="842" sy="76" w="15" h="18" x="305" y="125" layer="0" colour="#C6BDB2" size="10.76">
    <point x="312.5" y="135.5" pressure="0.91"/>
    <point x="313.77" y="133.13" pressure="0.91"/>
  </stroke>
  <stroke id="516" atlas="0" sx="1440" sy="0" w="17" h="18" x="158" y="98" layer="0" colour="#CFC6C4" size="10.76">
    <point x="167.5" y="105.5" pressure="0.91"/>
    <point x="166.15" y="107.83" pressure="0.91"/>
  </stroke>
  <stroke id="517" atlas="0" sx="1972" sy="38" w="16" h="18" x="25" y="15" layer="0" colour="#95898F" size="10.76">
    <point x="32.5" y="22.5" pressure="0.91"/>
    <point x="33.23" y="25.09" pressure="0.91"/>
  </stroke>
  <stroke id="518" atlas="0" sx="1458" sy="0" w="17" h="18" x="172" y="125" layer="0" colour="#534B4D" size="10.76">
    <point x="179.5" y="132.5" pressure="0.91"/>
    <point x="180.79" y="134.86" pressure="0.91"/>
  </stroke>
  <stroke id="519" atlas="0" sx="1989" sy="38" w="16" h="18" x="109" y="94" layer="0" colour="#AD8978" size="10.76">
    <point x="117.5" y="101.5" pressure="0.91"/>
    <point x="117.47" y="104.19" pressure="0.91"/>
  </stroke>
  <stroke id="520" atlas="0" sx="2006" sy="38" w="16" h="18" x="133" y="38" layer="0" colour="#7C6245" size="10.76">
    <point x="140.5" y="45.5" pressure="0.91"/>
    <point x="140.85" y="48.17" pressure="0.91"/>
  </stroke>
  <stroke id="521" atlas="0" sx="2023" sy="38" w="16" h="18" x="22" y="21" layer="0" colour="#1D1024" size="10.76">
    <point x="29.5" y="28.5" pressure="0.91"/>
    <point x="29.94" y="31.15" pressure="0.91"/>
  </stroke>
  <stroke id="522" atlas="0" sx="684" sy="95" w="18" h="17" x="88" y="220" layer="0" colour="#6A5B8E" size="10.76">
    <point x="98.5" y="227.5" pressure="0.91"/>
    <point x="96.31" y="229.06" pressure="0.91"/>
  </stroke>
  <stroke id="523" atlas="0" sx="0" sy="57" w="16" h="18" x="279" y="35" layer="0" colour="#939191" size="10.76">
    <point x="287.5" y="42.5" pressure="0.91"/>
    <point x="287.03" y="45.15" pressure="0.91"/>
  </stroke>
  <stroke id="524" atlas="0" sx="17" sy="57" w="16" h="18" x="240" y="26" layer="0" colour="#95825D" size="10.76">
    <point x="248.5" y="36.5" pressure="0.91"/>
    <point x="248.28" y="33.82" pressure="0.91"/>
  </stroke>
  <stroke id="525" atlas="0" sx="0" sy="149" w="18" h="16" x="166" y="202" layer="0" colour="#AD4A37" size="10.76">
    <point x="176.5" y="209.5" pressure="0.91"/>
    <point x="173.9" y="210.21" pressure="0.91"/>
  </stroke>
  <stroke id="526" atlas="0" sx="1476" sy="0" w="17" h="18" x="174" y="212" layer="0" colour="#907E9A" size="10.76">
    <point x="183.5" y="219.5" pressure="0.91"/>
    <point x="182.17" y="221.84" pressure="0.91"/>
  </stroke>
  <stroke id="527" atlas="0" sx="34" sy="57" w="16" h="18" x="6" y="213" layer="0" colour="#A78D93" size="10.76">
    <point x="13.5" y="223.5" pressure="0.91"/>
    <point x="13.78" y="220.82" pressure="0.91"/>
  </stroke>
  <stroke id="528" atlas="0" sx="19" sy="149" w="18" h="16" x="146" y="115" layer="0" colour="#17140E" size="10.76">
    <point x="153.5" y="123.5" pressure="0.91"/>
    <point x="156.0" y="122.5" pressure="0.91"/>
  </stroke>
  <stroke id="529" atlas="0" sx="51" sy="57" w="16" h="18" x="30" y="48" layer="0" colour="#3F3843" size="10.76">
    <point x="38.5" y="55.5" pressure="0.91"/>
    <point x="37.64" y="58.05" pressure="0.91"/>
  </stroke>
  <stroke id="530" atlas="0" sx="38" sy="149" w="18" h="16" x="89" y="100" layer="0" colour="#3D3E34" size="10.76">
    <point x="99.5" y="108.5" pressure="0.91"/>
    <point x="96.81" y="108.38" pressure="0.91"/>
  </stroke>
  <stroke id="531" atlas="0" sx="18" sy="166" w="16" h="16" x="217" y="224" layer="0" colour="#331E1E" size="10.76">
    <point x="224.5" y="231.5" pressure="0.91"/>
    <point x="225.16" y="234.11" pressure="0.91"/>
  </stroke>
  <stroke id="532" atlas="0" sx="703" sy="95" w="18" h="17" x="256" y="110" layer="0" colour="#CBC9CC" size="10.76">
    <point x="266.5" y="119.5" pressure="0.91"/>
    <point x="264.3" y="117.96" pressure="0.91"/>
  </stroke>
  <stroke id="533" atlas="0" sx="57" sy="149" w="18" h="16" x="142" y="153" layer="0" colour="#5E5E60" size="10.76">
    <point x="152.5" y="161.5" pressure="0.91"/>
    <point x="149.84" y="161.08" pressure="0.91"/>
  </stroke>
  <stroke id="534" atlas="0" sx="722" sy="95" w="18" h="17" x="6" y="138" layer="0" colour="#D1B7B0" size="10.76">
    <point x="13.5" y="145.5" pressure="0.91"/>
    <point x="15.9" y="146.72" pressure="0.91"/>
  </stroke>
  <stroke id="535" atlas="0" sx="76" sy="149" w="18" h="16" x="282" y="173" layer="0" colour="#171717" size="10.76">
    <point x="289.5" y="181.5" pressure="0.91"/>
    <point x="292.15" y="181.04" pressure="0.91"/>
  </stroke>
  <stroke id="536" atlas="0" sx="95" sy="149" w="18" h="16" x="302" y="100" layer="0" colour="#D1CDC3" size="10.76">
    <point x="309.5" y="108.5" pressure="0.91"/>
    <point x="312.14" y="108.01" pressure="0.91"/>
  </stroke>
  <stroke id="537" atlas="0" sx="1013" sy="76" w="14" h="18" x="0" y="146" layer="0" colour="#7A0F19" size="10.76">
    <point x="4.5" y="153.5" pressure="0.91"/>
    <point x="6.13" y="155.64" pressure="0.91"/>
  </stroke>
  <stroke id="538" atlas="0" sx="1494" sy="0" w="17" h="18" x="82" y="133" layer="0" colour="#7D6769" size="10.76">
    <point x="89.5" y="140.5" pressure="0.91"/>
    <point x="91.14" y="142.63" pressure="0.91"/>
  </stroke>
  <stroke id="539" atlas="0" sx="1512" sy="0" w="17" h="18" x="270" y="72" layer="0" colour="#BFB9B9" size="10.76">
    <point x="277.5" y="79.5" pressure="0.91"/>
    <point x="279.19" y="81.6" pressure="0.91"/>
  </stroke>
  <stroke id="540" atlas="0" sx="68" sy="57" w="16" h="18" x="3" y="10" layer="0" colour="#080517" size="10.76">
    <point x="11.5" y="20.5" pressure="0.91"/>
    <point x="11.13" y="17.83" pressure="0.91"/>
  </stroke>
  <stroke id="541" atlas="0" sx="114" sy="149" w="18" h="16" x="189" y="111" layer="0" colour="#F6F0EC" size="10.76">
    <point x="199.5" y="118.5" pressure="0.91"/>
    <point x="196.81" y="118.52" pressure="0.91"/>
  </stroke>
  <stroke id="542" atlas="0" sx="1403" sy="113" w="17" h="17" x="139" y="126" layer="0" colour="#000000" size="10.76">
    <point x="146.5" y="135.5" pressure="0.91"/>
    <point x="148.46" y="133.66" pressure="0.91"/>
  </stroke>
  <stroke id="543" atlas="0" sx="741" sy="95" w="18" h="17" x="19" y="201" layer="0" colour="#AA4937" size="10.76">
    <point x="29.5" y="208.5" pressure="0.91"/>
    <point x="27.04" y="209.6" pressure="0.91"/>
  </stroke>
  <stroke id="544" atlas="0" sx="2014" sy="149" w="17" h="16" x="159" y="0" layer="0" colour="#CEC8C5" size="10.76">
    <point x="166.5" y="8.5" pressure="0.91"/>
    <point x="167.93" y="6.22" pressure="0.91"/>
  </stroke>
  <stroke id="545" atlas="0" sx="85" sy="57" w="16" h="18" x="260" y="96" layer="0" colour="#2B1B12" size="10.76">
    <point x="268.5" y="103.5" pressure="0.91"/>
    <point x="268.44" y="106.19" pressure="0.91"/>
  </stroke>
  <stroke id="546" atlas="0" sx="760" sy="95" w="18" h="17" x="195" y="81" layer="0" colour="#BDB3AA" size="10.76">
    <point x="205.5" y="88.5" pressure="0.91"/>
    <point x="203.37" y="90.14" pressure="0.91"/>
  </stroke>
  <stroke id="547" atlas="0" sx="102" sy="57" w="16" h="18" x="224" y="48" layer="0" colour="#DED6CB" size="10.76">
    <point x="231.5" y="55.5" pressure="0.91"/>
    <point x="232.17" y="58.11" pressure="0.91"/>
  </stroke>
  <stroke id="548" atlas="0" sx="493" sy="166" w="18" h="15" x="294" y="190" layer="0" colour="#000000" size="10.76">
    <point x="301.5" y="197.5" pressure="0.91"/>
    <point x="304.19" y="197.5" pressure="0.91"/>
  </stroke>
  <stroke id="549" atlas="0" sx="779" sy="95" w="18" h="17" x="58" y="100" layer="0" colour="#E9E6EA" size="10.76">
    <point x="68.5" y="107.5" pressure="0.91"/>
    <point x="66.15" y="108.81" pressure="0.91"/>
  </stroke>
  <stroke id="550" atlas="0" sx="133" sy="149" w="18" h="16" x="213" y="47" layer="0" colour="#B5A7A5" size="10.76">
    <point x="223.5" y="55.5" pressure="0.91"/>
    <point x="220.95" y="54.64" pressure="0.91"/>
  </stroke>
  <stroke id="551" atlas="0" sx="119" sy="57" w="16" h="18" x="263" y="32" layer="0" colour="#756D56" size="10.76">
    <point x="271.5" y="39.5" pressure="0.91"/>
    <point x="270.9" y="42.12" pressure="0.91"/>
  </stroke>
  <stroke id="552" atlas="0" sx="152" sy="149" w="18" h="16" x="36" y="165" layer="0" colour="#D4814D" size="10.76">
    <point x="43.5" y="172.5" pressure="0.91"/>
    <point x="46.11" y="173.14" pressure="0.91"/>
  </stroke>
  <stroke id="553" atlas="0" sx="171" sy="149" w="18" h="16" x="190" y="51" layer="0" colour="#C3B2B1" size="10.76">
    <point x="197.5" y="59.5" pressure="0.91"/>
    <point x="200.08" y="58.73" pressure="0.91"/>
  </stroke>
  <stroke id="554" atlas="0" sx="858" sy="76" w="15" h="18" x="244" y="114" layer="0" colour="#939090" size="10.76">
    <point x="251.5" y="124.5" pressure="0.91"/>
    <point x="251.49" y="121.81" pressure="0.91"/>
  </stroke>
  <stroke id="555" atlas="0" sx="136" sy="57" w="16" h="18" x="12" y="196" layer="0" colour="#B5543F" size="10.76">
    <point x="20.5" y="203.5" pressure="0.91"/>
    <point x="19.71" y="206.07" pressure="0.91"/>
  </stroke>
  <stroke id="556" atlas="0" sx="1530" sy="0" w="17" h="18" x="40" y="80" layer="0" colour="#958685" size="10.76">
    <point x="47.5" y="87.5" pressure="0.91"/>
    <point x="49.02" y="89.72" pressure="0.91"/>
  </stroke>
  <stroke id="557" atlas="0" sx="798" sy="95" w="18" h="17" x="121" y="98" layer="0" colour="#CBAB96" size="10.76">
    <point x="128.5" y="105.5" pressure="0.91"/>
    <point x="130.73" y="107.01" pressure="0.91"/>
  </stroke>
  <stroke id="558" atlas="0" sx="153" sy="57" w="16" h="18" x="67" y="28" layer="0" colour="#E2D5C9" size="10.76">
    <point x="74.5" y="35.5" pressure="0.91"/>
    <point x="75.16" y="38.11" pressure="0.91"/>
  </stroke>
  <stroke id="559" atlas="0" sx="170" sy="57" w="16" h="18" x="119" y="186" layer="0" colour="#D3852E" size="10.76">
    <point x="127.5" y="196.5" pressure="0.91"/>
    <point x="126.96" y="193.86" pressure="0.91"/>
  </stroke>
  <stroke id="560" atlas="0" sx="190" sy="149" w="18" h="16" x="242" y="176" layer="0" colour="#090707" size="10.76">
    <point x="249.5" y="184.5" pressure="0.91"/>
    <point x="252.12" y="183.9" pressure="0.91"/>
  </stroke>
  <stroke id="561" atlas="0" sx="187" sy="57" w="16" h="18" x="29" y="32" layer="0" colour="#5F565F" size="10.76">
    <point x="36.5" y="39.5" pressure="0.91"/>
    <point x="37.29" y="42.07" pressure="0.91"/>
  </stroke>
  <stroke id="562" atlas="0" sx="204" sy="57" w="16" h="18" x="99" y="5" layer="0" colour="#C0B7B5" size="10.76">
    <point x="106.5" y="12.5" pressure="0.91"/>
    <point x="107.37" y="15.04" pressure="0.91"/>
  </stroke>
  <stroke id="563" atlas="0" sx="209" sy="149" w="18" h="16" x="90" y="212" layer="0" colour="#B25E7F" size="10.76">
    <point x="97.5" y="220.5" pressure="0.91"/>
    <point x="100.09" y="219.76" pressure="0.91"/>
  </stroke>
  <stroke id="564" atlas="0" sx="228" sy="149" w="18" h="16" x="122" y="119" layer="0" colour="#120906" size="10.76">
    <point x="129.5" y="126.5" pressure="0.91"/>
    <point x="132.14" y="127.03" pressure="0.91"/>
  </stroke>
  <stroke id="565" atlas="0" sx="221" sy="57" w="16" h="18" x="196" y="100" layer="0" colour="#F5E5E4" size="10.76">
    <point x="204.5" y="107.5" pressure="0.91"/>
    <point x="203.78" y="110.09" pressure="0.91"/>
  </stroke>
  <stroke id="566" atlas="0" sx="817" sy="95" w="18" h="17" x="30" y="56" layer="0" colour="#BFB4AE" size="10.76">
    <point x="40.5" y="63.5" pressure="0.91"/>
    <point x="38.39" y="65.17" pressure="0.91"/>
  </stroke>
  <stroke id="567" atlas="0" sx="247" sy="149" w="18" h="16" x="70" y="188" layer="0" colour="#C54034" size="10.76">
    <point x="77.5" y="195.5" pressure="0.91"/>
    <point x="80.15" y="195.99" pressure="0.91"/>
  </stroke>
  <stroke id="568" atlas="0" sx="1375" sy="166" w="17" h="12" x="15" y="0" layer="0" colour="#7A7179" size="10.76">
    <point x="24.5" y="1.5" pressure="0.91"/>
    <point x="23.46" y="3.98" pressure="0.91"/>
  </stroke>
  <stroke id="569" atlas="0" sx="1028" sy="76" w="14" h="18" x="306" y="68" layer="0" colour="#CFCBCB" size="10.76">
    <point x="315.5" y="78.5" pressure="0.91"/>
    <point x="314.35" y="76.07" pressure="0.91"/>
  </stroke>
  <stroke id="570" atlas="0" sx="1548" sy="0" w="17" h="18" x="47" y="141" layer="0" colour="#FFA068" size="10.76">
    <point x="56.5" y="148.5" pressure="0.91"/>
    <point x="55.28" y="150.9" pressure="0.91"/>
  </stroke>
  <stroke id="571" atlas="0" sx="1211" sy="166" w="16" h="13" x="77" y="0" layer="0" colour="#B9ADAB" size="10.76">
    <point x="85.5" y="2.5" pressure="0.91"/>
    <point x="84.73" y="5.08" pressure="0.91"/>
  </stroke>
  <stroke id="572" atlas="0" sx="836" sy="95" w="18" h="17" x="126" y="82" layer="0" colour="#FFDFC7" size="10.76">
    <point x="136.5" y="89.5" pressure="0.91"/>
    <point x="134.05" y="90.61" pressure="0.91"/>
  </stroke>
  <stroke id="573" atlas="0" sx="266" sy="149" w="18" h="16" x="6" y="81" layer="0" colour="#570925" size="10.76">
    <point x="16.5" y="88.5" pressure="0.91"/>
    <point x="13.94" y="89.33" pressure="0.91"/>
  </stroke>
  <stroke id="574" atlas="0" sx="1566" sy="0" w="17" h="18" x="141" y="212" layer="0" colour="#ECB278" size="10.76">
    <point x="150.5" y="219.5" pressure="0.91"/>
    <point x="149.46" y="221.98" pressure="0.91"/>
  </stroke>
  <stroke id="575" atlas="0" sx="238" sy="57" w="16" h="18" x="233" y="20" layer="0" colour="#F4ECE9" size="10.76">
    <point x="241.5" y="30.5" pressure="0.91"/>
    <point x="241.0" y="27.86" pressure="0.91"/>
  </stroke>
  <stroke id="576" atlas="0" sx="1421" sy="113" w="17" h="17" x="94" y="121" layer="0" colour="#383531" size="10.76">
    <point x="103.5" y="130.5" pressure="0.91"/>
    <point x="101.71" y="128.49" pressure="0.91"/>
  </stroke>
  <stroke id="577" atlas="0" sx="1584" sy="0" w="17" h="18" x="133" y="6" layer="0" colour="#CEB296" size="10.76">
    <point x="142.5" y="13.5" pressure="0.91"/>
    <point x="141.13" y="15.81" pressure="0.91"/>
  </stroke>
  <stroke id="578" atlas="0" sx="1602" sy="0" w="17" h="18" x="69" y="95" layer="0" colour="#B9B5B9" size="10.76">
    <point x="76.5" y="105.5" pressure="0.91"/>
    <point x="77.62" y="103.05" pressure="0.91"/>
  </stroke>
  <stroke id="579" atlas="0" sx="1620" sy="0" w="17" h="18" x="149" y="189" layer="0" colour="#8B2D2A" size="10.76">
    <point x="158.5" y="196.5" pressure="0.91"/>
    <point x="157.3" y="198.91" pressure="0.91"/>
  </stroke>
  <stroke id="580" atlas="0" sx="285" sy="149" w="18" h="16" x="136" y="0" layer="0" colour="#988E89" size="10.76">
    <point x="143.5" y="7.5" pressure="0.91"/>
    <point x="146.13" y="8.08" pressure="0.91"/>
  </stroke>
  <stroke id="581" atlas="0" sx="255" sy="57" w="16" h="18" x="248" y="63" layer="0" colour="#49433C" size="10.76">
    <point x="256.5" y="73.5" pressure="0.91"/>
    <point x="256.42" y="70.81" pressure="0.91"/>
  </stroke>
  <stroke id="582" atlas="0" sx="272" sy="57" w="16" h="18" x="280" y="102" layer="0" colour="#E0DACC" size="10.76">
    <point x="287.5" y="109.5" pressure="0.91"/>
    <point x="287.76" y="112.18" pressure="0.91"/>
  </stroke>
  <stroke id="583" atlas="0" sx="1072" sy="76" w="13" h="18" x="0" y="198" layer="0" colour="#BFB1B5" size="10.76">
    <point x="5.5" y="208.5" pressure="0.91"/>
    <point x="5.19" y="205.83" pressure="0.91"/>
  </stroke>
  <stroke id="584" atlas="0" sx="289" sy="57" w="16" h="18" x="202" y="204" layer="0" colour="#D66A28" size="10.76">
    <point x="209.5" y="214.5" pressure="0.91"/>
    <point x="210.05" y="211.87" pressure="0.91"/>
  </stroke>
  <stroke id="585" atlas="0" sx="855" sy="95" w="18" h="17" x="49" y="84" layer="0" colour="#A09B95" size="10.76">
    <point x="59.5" y="91.5" pressure="0.91"/>
    <point x="57.26" y="92.98" pressure="0.91"/>
  </stroke>
  <stroke id="586" atlas="0" sx="306" sy="57" w="16" h="18" x="187" y="182" layer="0" colour="#FB4C4A" size="10.76">
    <point x="194.5" y="189.5" pressure="0.91"/>
    <point x="195.32" y="192.06" pressure="0.91"/>
  </stroke>
  <stroke id="587" atlas="0" sx="874" sy="95" w="18" h="17" x="152" y="84" layer="0" colour="#857B5C" size="10.76">
    <point x="162.5" y="91.5" pressure="0.91"/>
    <point x="160.2" y="92.9" pressure="0.91"/>
  </stroke>
  <stroke id="588" atlas="0" sx="304" sy="149" w="18" h="16" x="276" y="0" layer="0" colour="#AC9E9D" size="10.76">
    <point x="286.5" y="8.5" pressure="0.91"/>
    <point x="284.11" y="7.27" pressure="0.91"/>
  </stroke>
  <stroke id="589" atlas="0" sx="893" sy="95" w="18" h="17" x="114" y="79" layer="0" colour="#EED1AD" size="10.76">
    <point x="124.5" y="88.5" pressure="0.91"/>
    <point x="122.29" y="86.96" pressure="0.91"/>
  </stroke>
  <stroke id="590" atlas="0" sx="1638" sy="0" w="17" h="18" x="66" y="80" layer="0" colour="#E7D8D9" size="10.76">
    <point x="75.5" y="87.5" pressure="0.91"/>
    <point x="74.43" y="89.97" pressure="0.91"/>
  </stroke>
  <stroke id="591" atlas="0" sx="35" sy="166" w="16" h="16" x="51" y="224" layer="0" colour="#D73832" size="10.76">
    <point x="58.5" y="234.5" pressure="0.91"/>
    <point x="59.27" y="231.92" pressure="0.91"/>
  </stroke>
  <stroke id="592" atlas="0" sx="323" sy="57" w="16" h="18" x="95" y="181" layer="0" colour="#CF6A36" size="10.76">
    <point x="102.5" y="191.5" pressure="0.91"/>
    <point x="102.91" y="188.84" pressure="0.91"/>
  </stroke>
  <stroke id="593" atlas="0" sx="912" sy="95" w="18" h="17" x="143" y="188" layer="0" colour="#774433" size="10.76">
    <point x="150.5" y="197.5" pressure="0.91"/>
    <point x="152.89" y="196.26" pressure="0.91"/>
  </stroke>
  <stroke id="594" atlas="0" sx="1656" sy="0" w="17" h="18" x="60" y="181" layer="0" colour="#FBAA55" size="10.76">
    <point x="69.5" y="191.5" pressure="0.91"/>
    <point x="68.06" y="189.23" pressure="0.91"/>
  </stroke>
  <stroke id="595" atlas="0" sx="931" sy="95" w="18" h="17" x="238" y="130" layer="0" colour="#B1AEB1" size="10.76">
    <point x="245.5" y="137.5" pressure="0.91"/>
    <point x="247.87" y="138.78" pressure="0.91"/>
  </stroke>
  <stroke id="596" atlas="0" sx="323" sy="149" w="18" h="16" x="178" y="86" layer="0" colour="#CBBEBD" size="10.76">
    <point x="188.5" y="93.5" pressure="0.91"/>
    <point x="185.81" y="93.56" pressure="0.91"/>
  </stroke>
  <stroke id="597" atlas="0" sx="950" sy="95" w="18" h="17" x="257" y="102" layer="0" colour="#615651" size="10.76">
    <point x="267.5" y="111.5" pressure="0.91"/>
    <point x="265.2" y="110.1" pressure="0.91"/>
  </stroke>
  <stroke id="598" atlas="0" sx="969" sy="95" w="18" h="17" x="229" y="150" layer="0" colour="#77716E" size="10.76">
    <point x="239.5" y="157.5" pressure="0.91"/>
    <point x="237.12" y="158.75" pressure="0.91"/>
  </stroke>
  <stroke id="599" atlas="0" sx="342" sy="149" w="18" h="16" x="136" y="173" layer="0" colour="#301D1C" size="10.76">
    <point x="146.5" y="180.5" pressure="0.91"/>
    <point x="143.85" y="180.97" pressure="0.91"/>
  </stroke>
  <stroke id="600" atlas="0" sx="1439" sy="113" w="17" h="17" x="284" y="2" layer="0" colour="#96908A" size="10.76">
    <point x="293.5" y="11.5" pressure="0.91"/>
    <point x="291.56" y="9.64" pressure="0.91"/>
  </stroke>
  <stroke id="601" atlas="0" sx="1674" sy="0" w="17" h="18" x="26" y="85" layer="0" colour="#8E1526" size="10.76">
    <point x="33.5" y="92.5" pressure="0.91"/>
    <point x="34.78" y="94.87" pressure="0.91"/>
  </stroke>
  <stroke id="602" atlas="0" sx="1692" sy="0" w="17" h="18" x="17" y="49" layer="0" colour="#090631" size="10.76">
    <point x="24.5" y="56.5" pressure="0.91"/>
    <point x="25.66" y="58.93" pressure="0.91"/>
  </stroke>
  <stroke id="603" atlas="0" sx="340" sy="57" w="16" h="18" x="59" y="164" layer="0" colour="#DC4E44" size="10.76">
    <point x="67.5" y="174.5" pressure="0.91"/>
    <point x="67.38" y="171.81" pressure="0.91"/>
  </stroke>
  <stroke id="604" atlas="0" sx="357" sy="57" w="16" h="18" x="262" y="141" layer="0" colour="#A9A69F" size="10.76">
    <point x="269.5" y="148.5" pressure="0.91"/>
    <point x="270.48" y="151.01" pressure="0.91"/>
  </stroke>
  <stroke id="605" atlas="0" sx="1710" sy="0" w="17" h="18" x="5" y="190" layer="0" colour="#75291C" size="10.76">
    <point x="14.5" y="200.5" pressure="0.91"/>
    <point x="12.79" y="198.43" pressure="0.91"/>
  </stroke>
  <stroke id="606" atlas="0" sx="374" sy="57" w="16" h="18" x="271" y="26" layer="0" colour="#9B9998" size="10.76">
    <point x="279.5" y="36.5" pressure="0.91"/>
    <point x="279.2" y="33.83" pressure="0.91"/>
  </stroke>
  <stroke id="607" atlas="0" sx="1728" sy="0" w="17" h="18" x="143" y="203" layer="0" colour="#803A34" size="10.76">
    <point x="152.5" y="210.5" pressure="0.91"/>
    <point x="150.98" y="212.72" pressure="0.91"/>
  </stroke>
  <stroke id="608" atlas="0" sx="361" sy="149" w="18" h="16" x="70" y="42" layer="0" colour="#DBD5C6" size="10.76">
    <point x="80.5" y="50.5" pressure="0.91"/>
    <point x="78.0" y="49.5" pressure="0.91"/>
  </stroke>
  <stroke id="609" atlas="0" sx="391" sy="57" w="16" h="18" x="213" y="1" layer="0" colour="#BDB3B3" size="10.76">
    <point x="220.5" y="8.5" pressure="0.91"/>
    <point x="221.01" y="11.14" pressure="0.91"/>
  </stroke>
  <stroke id="610" atlas="0" sx="988" sy="95" w="18" h="17" x="163" y="44" layer="0" colour="#211008" size="10.76">
    <point x="170.5" y="51.5" pressure="0.91"/>
    <point x="172.8" y="52.89" pressure="0.91"/>
  </stroke>
  <stroke id="611" atlas="0" sx="408" sy="57" w="16" h="18" x="238" y="2" layer="0" colour="#A39990" size="10.76">
    <point x="245.5" y="12.5" pressure="0.91"/>
    <point x="245.57" y="9.81" pressure="0.91"/>
  </stroke>
  <stroke id="612" atlas="0" sx="1007" sy="95" w="18" h="17" x="177" y="112" layer="0" colour="#CFC8C3" size="10.76">
    <point x="187.5" y="119.5" pressure="0.91"/>
    <point x="185.03" y="120.56" pressure="0.91"/>
  </stroke>
  <stroke id="613" atlas="0" sx="1026" sy="95" w="18" h="17" x="78" y="86" layer="0" colour="#ECE3E7" size="10.76">
    <point x="85.5" y="95.5" pressure="0.91"/>
    <point x="87.69" y="93.94" pressure="0.91"/>
  </stroke>
  <stroke id="614" atlas="0" sx="425" sy="57" w="16" h="18" x="226" y="135" layer="0" colour="#C8C4C5" size="10.76">
    <point x="233.5" y="145.5" pressure="0.91"/>
    <point x="234.42" y="142.97" pressure="0.91"/>
  </stroke>
  <stroke id="615" atlas="0" sx="1746" sy="0" w="17" h="18" x="14" y="156" layer="0" colour="#72494D" size="10.76">
    <point x="21.5" y="163.5" pressure="0.91"/>
    <point x="22.88" y="165.81" pressure="0.91"/>
  </stroke>
  <stroke id="616" atlas="0" sx="1045" sy="95" w="18" h="17" x="220" y="18" layer="0" colour="#BAAFAC" size="10.76">
    <point x="227.5" y="25.5" pressure="0.91"/>
    <point x="229.67" y="27.09" pressure="0.91"/>
  </stroke>
  <stroke id="617" atlas="0" sx="442" sy="57" w="16" h="18" x="261" y="153" layer="0" colour="#6A6560" size="10.76">
    <point x="268.5" y="160.5" pressure="0.91"/>
    <point x="268.74" y="163.18" pressure="0.91"/>
  </stroke>
  <stroke id="618" atlas="0" sx="1457" sy="113" w="17" h="17" x="46" y="22" layer="0" colour="#A0968E" size="10.76">
    <point x="53.5" y="31.5" pressure="0.91"/>
    <point x="55.3" y="29.5" pressure="0.91"/>
  </stroke>
  <stroke id="619" atlas="0" sx="1064" sy="95" w="18" h="17" x="220" y="94" layer="0" colour="#D0BFBB" size="10.76">
    <point x="227.5" y="103.5" pressure="0.91"/>
    <point x="229.89" y="102.27" pressure="0.91"/>
  </stroke>
  <stroke id="620" atlas="0" sx="459" sy="57" w="16" h="18" x="234" y="72" layer="0" colour="#DFDCE2" size="10.76">
    <point x="242.5" y="82.5" pressure="0.91"/>
    <point x="241.78" y="79.91" pressure="0.91"/>
  </stroke>
  <stroke id="621" atlas="0" sx="512" sy="166" w="18" h="15" x="248" y="225" layer="0" colour="#2A2316" size="10.76">
    <point x="255.5" y="233.5" pressure="0.91"/>
    <point x="258.19" y="233.39" pressure="0.91"/>
  </stroke>
  <stroke id="622" atlas="0" sx="1371" sy="196" w="18" h="9" x="12" y="231" layer="0" colour="#E9A171" size="10.76">
    <point x="19.5" y="238.5" pressure="0.91"/>
    <point x="22.11" y="239.16" pressure="0.91"/>
  </stroke>
  <stroke id="623" atlas="0" sx="476" sy="57" w="16" h="18" x="10" y="189" layer="0" colour="#74171F" size="10.76">
    <point x="18.5" y="196.5" pressure="0.91"/>
    <point x="17.68" y="199.06" pressure="0.91"/>
  </stroke>
  <stroke id="624" atlas="0" sx="1475" sy="113" w="17" h="17" x="170" y="11" layer="0" colour="#C6B9B6" size="10.76">
    <point x="177.5" y="18.5" pressure="0.91"/>
    <point x="179.49" y="20.31" pressure="0.91"/>
  </stroke>
  <stroke id="625" atlas="0" sx="1493" sy="113" w="17" h="17" x="283" y="53" layer="0" colour="#CDC8C6" size="10.76">
    <point x="292.5" y="62.5" pressure="0.91"/>
    <point x="290.6" y="60.59" pressure="0.91"/>
  </stroke>
  <stroke id="626" atlas="0" sx="1764" sy="0" w="17" h="18" x="39" y="19" layer="0" colour="#AA9D99" size="10.76">
    <point x="46.5" y="29.5" pressure="0.91"/>
    <point x="47.81" y="27.15" pressure="0.91"/>
  </stroke>
  <stroke id="627" atlas="0" sx="1083" sy="95" w="18" h="17" x="77" y="215" layer="0" colour="#F67D50" size="10.76">
    <point x="84.5" y="222.5" pressure="0.91"/>
    <point x="86.94" y="223.63" pressure="0.91"/>
  </stroke>
  <stroke id="628" atlas="0" sx="380" sy="149" w="18" h="16" x="162" y="185" layer="0" colour="#E07E34" size="10.76">
    <point x="172.5" y="192.5" pressure="0.91"/>
    <point x="169.81" y="192.54" pressure="0.91"/>
  </stroke>
  <stroke id="629" atlas="0" sx="1511" sy="113" w="17" h="17" x="67" y="87" layer="0" colour="#E8E1DB" size="10.76">
    <point x="76.5" y="94.5" pressure="0.91"/>
    <point x="74.5" y="96.3" pressure="0.91"/>
  </stroke>
  <stroke id="630" atlas="0" sx="1017" sy="166" w="17" h="14" x="111" y="226" layer="0" colour="#9E90C0" size="10.76">
    <point x="118.5" y="236.5" pressure="0.91"/>
    <point x="119.89" y="234.2" pressure="0.91"/>
  </stroke>
  <stroke id="631" atlas="0" sx="493" sy="57" w="16" h="18" x="64" y="216" layer="0" colour="#AA2625" size="10.76">
    <point x="72.5" y="226.5" pressure="0.91"/>
    <point x="71.62" y="223.96" pressure="0.91"/>
  </stroke>
  <stroke id="632" atlas="0" sx="1102" sy="95" w="18" h="17" x="256" y="58" layer="0" colour="#633306" size="10.76">
    <point x="263.5" y="65.5" pressure="0.91"/>
    <point x="265.73" y="67.0" pressure="0.91"/>
  </stroke>
  <stroke id="633" atlas="0" sx="1121" sy="95" w="18" h="17" x="189" y="14" layer="0" colour="#F1E6DF" size="10.76">
    <point x="199.5" y="21.5" pressure="0.91"/>
    <point x="197.04" y="22.6" pressure="0.91"/>
  </stroke>
  <stroke id="634" atlas="0" sx="1782" sy="0" w="17" h="18" x="112" y="181" layer="0" colour="#C97630" size="10.76">
    <point x="121.5" y="191.5" pressure="0.91"/>
    <point x="120.15" y="189.17" pressure="0.91"/>
  </stroke>
  <stroke id="635" atlas="0" sx="510" sy="57" w="16" h="18" x="296" y="57" layer="0" colour="#969392" size="10.76">
    <point x="304.5" y="67.5" pressure="0.91"/>
    <point x="304.13" y="64.84" pressure="0.91"/>
  </stroke>
  <stroke id="636" atlas="0" sx="1800" sy="0" w="17" h="18" x="229" y="6" layer="0" colour="#C4BBB8" size="10.76">
    <point x="238.5" y="16.5" pressure="0.91"/>
    <point x="237.37" y="14.06" pressure="0.91"/>
  </stroke>
  <stroke id="637" atlas="0" sx="399" sy="149" w="18" h="16" x="98" y="66" layer="0" colour="#7C6857" size="10.76">
    <point x="108.5" y="74.5" pressure="0.91"/>
    <point x="105.83" y="74.19" pressure="0.91"/>
  </stroke>
  <stroke id="638" atlas="0" sx="418" sy="149" w="18" h="16" x="197" y="132" layer="0" colour="#FDF6F7" size="10.76">
    <point x="204.5" y="140.5" pressure="0.91"/>
    <point x="207.19" y="140.39" pressure="0.91"/>
  </stroke>
  <stroke id="639" atlas="0" sx="1818" sy="0" w="17" h="18" x="231" y="109" layer="0" colour="#C7C5CC" size="10.76">
    <point x="240.5" y="116.5" pressure="0.91"/>
    <point x="239.07" y="118.78" pressure="0.91"/>
  </stroke>
  <stroke id="640" atlas="0" sx="437" sy="149" w="18" h="16" x="34" y="145" layer="0" colour="#E68570" size="10.76">
    <point x="44.5" y="153.5" pressure="0.91"/>
    <point x="41.81" y="153.46" pressure="0.91"/>
  </stroke>
  <stroke id="641" atlas="0" sx="1836" sy="0" w="17" h="18" x="0" y="42" layer="0" colour="#212464" size="10.76">
    <point x="7.5" y="52.5" pressure="0.91"/>
    <point x="9.04" y="50.29" pressure="0.91"/>
  </stroke>
  <stroke id="642" atlas="0" sx="527" sy="57" w="16" h="18" x="79" y="184" layer="0" colour="#E88C41" size="10.76">
    <point x="86.5" y="191.5" pressure="0.91"/>
    <point x="86.89" y="194.16" pressure="0.91"/>
  </stroke>
  <stroke id="643" atlas="0" sx="1140" sy="95" w="18" h="17" x="233" y="194" layer="0" colour="#242424" size="10.76">
    <point x="243.5" y="203.5" pressure="0.91"/>
    <point x="241.47" y="201.73" pressure="0.91"/>
  </stroke>
  <stroke id="644" atlas="0" sx="1159" sy="95" w="18" h="17" x="165" y="71" layer="0" colour="#53423C" size="10.76">
    <point x="175.5" y="78.5" pressure="0.91"/>
    <point x="173.41" y="80.2" pressure="0.91"/>
  </stroke>
  <stroke id="645" atlas="0" sx="1284" sy="196" w="18" h="10" x="223" y="230" layer="0" colour="#000000" size="10.76">
    <point x="230.5" y="237.5" pressure="0.91"/>
    <point x="233.13" y="238.04" pressure="0.91"/>
  </stroke>
  <stroke id="646" atlas="0" sx="544" sy="57" w="16" h="18" x="304" y="81" layer="0" colour="#95928E" size="10.76">
    <point x="313.5" y="91.5" pressure="0.91"/>
    <point x="312.23" y="89.13" pressure="0.91"/>
  </stroke>
  <stroke id="647" atlas="0" sx="561" sy="57" w="16" h="18" x="7" y="35" layer="0" colour="#110A1A" size="10.76">
    <point x="14.5" y="42.5" pressure="0.91"/>
    <point x="15.28" y="45.08" pressure="0.91"/>
  </stroke>
  <stroke id="648" atlas="0" sx="1854" sy="0" w="17" h="18" x="255" y="82" layer="0" colour="#2F1505" size="10.76">
    <point x="262.5" y="89.5" pressure="0.91"/>
    <point x="263.92" y="91.78" pressure="0.91"/>
  </stroke>
  <stroke id="649" atlas="0" sx="1529" sy="113" w="17" h="17" x="104" y="213" layer="0" colour="#8B5171" size="10.76">
    <point x="111.5" y="220.5" pressure="0.91"/>
    <point x="113.45" y="222.35" pressure="0.91"/>
  </stroke>
  <stroke id="650" atlas="0" sx="1872" sy="0" w="17" h="18" x="81" y="177" layer="0" colour="#FF5F4D" size="10.76">
    <point x="88.5" y="184.5" pressure="0.91"/>
    <point x="89.99" y="186.74" pressure="0.91"/>
  </stroke>
  <stroke id="651" atlas="0" sx="578" sy="57" w="16" h="18" x="81" y="197" layer="0" colour="#FFAE4F" size="10.76">
    <point x="89.5" y="204.5" pressure="0.91"/>
    <point x="89.41" y="207.19" pressure="0.91"/>
  </stroke>
  <stroke id="652" atlas="0" sx="1178" sy="95" w="18" h="17" x="97" y="96" layer="0" colour="#000000" size="10.76">
    <point x="107.5" y="105.5" pressure="0.91"/>
    <point x="105.24" y="104.03" pressure="0.91"/>
  </stroke>
  <stroke id="653" atlas="0" sx="595" sy="57" w="16" h="18" x="249" y="119" layer="0" colour="#B5AFAC" size="10.76">
    <point x="256.5" y="126.5" pressure="0.91"/>
    <point x="257.44" y="129.02" pressure="0.91"/>
  </stroke>
  <stroke id="654" atlas="0" sx="612" sy="57" w="16" h="18" x="78" y="140" layer="0" colour="#7E4E40" size="10.76">
    <point x="86.5" y="150.5" pressure="0.91"/>
    <point x="85.99" y="147.86" pressure="0.91"/>
  </stroke>
  <stroke id="655" atlas="0" sx="117" sy="166" w="13" h="16" x="307" y="161" layer="0" colour="#807A73" size="10.76">
    <point x="314.5" y="169.5" pressure="0.91"/>
    <point x="317.19" y="169.46" pressure="0.91"/>
  </stroke>
  <stroke id="656" atlas="0" sx="1547" sy="113" w="17" h="17" x="0" y="141" layer="0" colour="#763E2D" size="10.76">
    <point x="7.5" y="148.5" pressure="0.91"/>
    <point x="9.37" y="150.44" pressure="0.91"/>
  </stroke>
  <stroke id="657" atlas="0" sx="1565" sy="113" w="17" h="17" x="177" y="177" layer="0" colour="#C83822" size="10.76">
    <point x="186.5" y="184.5" pressure="0.91"/>
    <point x="184.7" y="186.5" pressure="0.91"/>
  </stroke>
  <stroke id="658" atlas="0" sx="629" sy="57" w="16" h="18" x="261" y="75" layer="0" colour="#59361C" size="10.76">
    <point x="268.5" y="82.5" pressure="0.91"/>
    <point x="268.67" y="85.18" pressure="0.91"/>
  </stroke>
  <stroke id="659" atlas="0" sx="1890" sy="0" w="17" h="18" x="137" y="204" layer="0" colour="#A2481E" size="10.76">
    <point x="144.5" y="214.5" pressure="0.91"/>
    <point x="145.87" y="212.19" pressure="0.91"/>
  </stroke>
  <stroke id="660" atlas="0" sx="646" sy="57" w="16" h="18" x="155" y="122" layer="0" colour="#17160F" size="10.76">
    <point x="162.5" y="129.5" pressure="0.91"/>
    <point x="162.61" y="132.19" pressure="0.91"/>
  </stroke>
  <stroke id="661" atlas="0" sx="456" sy="149" w="18" h="16" x="210" y="55" layer="0" colour="#B1A6A1" size="10.76">
    <point x="220.5" y="62.5" pressure="0.91"/>
    <point x="217.81" y="62.56" pressure="0.91"/>
  </stroke>
  <stroke id="662" atlas="0" sx="1197" sy="95" w="18" h="17" x="234" y="151" layer="0" colour="#8F8C8E" size="10.76">
    <point x="244.5" y="160.5" pressure="0.91"/>
    <point x="242.39" y="158.83" pressure="0.91"/>
  </stroke>
  <stroke id="663" atlas="0" sx="1908" sy="0" w="17" h="18" x="63" y="114" layer="0" colour="#BEB5B3" size="10.76">
    <point x="70.5" y="124.5" pressure="0.91"/>
    <point x="71.61" y="122.05" pressure="0.91"/>
  </stroke>
  <stroke id="664" atlas="0" sx="475" sy="149" w="18" h="16" x="108" y="204" layer="0" colour="#FFAA55" size="10.76">
    <point x="115.5" y="212.5" pressure="0.91"/>
    <point x="118.04" y="211.63" pressure="0.91"/>
  </stroke>
  <stroke id="665" atlas="0" sx="494" sy="149" w="18" h="16" x="168" y="36" layer="0" colour="#4F4F18" size="10.76">
    <point x="178.5" y="44.5" pressure="0.91"/>
    <point x="175.83" y="44.19" pressure="0.91"/>
  </stroke>
  <stroke id="666" atlas="0" sx="513" sy="149" w="18" h="16" x="196" y="92" layer="0" colour="#C2B7B3" size="10.76">
    <point x="203.5" y="99.5" pressure="0.91"/>
    <point x="206.13" y="100.08" pressure="0.91"/>
  </stroke>
  <stroke id="667" atlas="0" sx="532" sy="149" w="18" h="16" x="125" y="45" layer="0" colour="#C6AB92" size="10.76">
    <point x="135.5" y="52.5" pressure="0.91"/>
    <point x="132.81" y="52.56" pressure="0.91"/>
  </stroke>
  <stroke id="668" atlas="0" sx="1216" sy="95" w="18" h="17" x="295" y="99" layer="0" colour="#D0CBBF" size="10.76">
    <point x="302.5" y="108.5" pressure="0.91"/>
    <point x="304.98" y="107.46" pressure="0.91"/>
  </stroke>
  <stroke id="669" atlas="0" sx="1235" sy="95" w="18" h="17" x="236" y="163" layer="0" colour="#796E63" size="10.76">
    <point x="243.5" y="172.5" pressure="0.91"/>
    <point x="245.75" y="171.02" pressure="0.91"/>
  </stroke>
  <stroke id="670" atlas="0" sx="1453" sy="183" w="17" h="11" x="117" y="0" layer="0" colour="#ADA8A3" size="10.76">
    <point x="124.5" y="3.5" pressure="0.91"/>
    <point x="126.18" y="1.4" pressure="0.91"/>
  </stroke>
  <stroke id="671" atlas="0" sx="1926" sy="0" w="17" h="18" x="88" y="123" layer="0" colour="#A19FA0" size="10.76">
    <point x="97.5" y="133.5" pressure="0.91"/>
    <point x="95.94" y="131.31" pressure="0.91"/>
  </stroke>
  <stroke id="672" atlas="0" sx="663" sy="57" w="16" h="18" x="198" y="113" layer="0" colour="#E3DEDD" size="10.76">
    <point x="205.5" y="123.5" pressure="0.91"/>
    <point x="205.98" y="120.85" pressure="0.91"/>
  </stroke>
  <stroke id="673" atlas="0" sx="1254" sy="95" w="18" h="17" x="202" y="163" layer="0" colour="#C48235" size="10.76">
    <point x="209.5" y="172.5" pressure="0.91"/>
    <point x="211.74" y="171.01" pressure="0.91"/>
  </stroke>
  <stroke id="674" atlas="0" sx="680" sy="57" w="16" h="18" x="123" y="80" layer="0" colour="#DFBDA0" size="10.76">
    <point x="130.5" y="87.5" pressure="0.91"/>
    <point x="130.6" y="90.19" pressure="0.91"/>
  </stroke>
  <stroke id="675" atlas="0" sx="697" sy="57" w="16" h="18" x="177" y="92" layer="0" colour="#D8CDCC" size="10.76">
    <point x="185.5" y="99.5" pressure="0.91"/>
    <point x="184.76" y="102.09" pressure="0.91"/>
  </stroke>
  <stroke id="676" atlas="0" sx="1273" sy="95" w="18" h="17" x="268" y="211" layer="0" colour="#2B2A29" size="10.76">
    <point x="278.5" y="220.5" pressure="0.91"/>
    <point x="276.13" y="219.23" pressure="0.91"/>
  </stroke>
  <stroke id="677" atlas="0" sx="1944" sy="0" w="17" h="18" x="280" y="48" layer="0" colour="#AEABAD" size="10.76">
    <point x="289.5" y="55.5" pressure="0.91"/>
    <point x="288.22" y="57.86" pressure="0.91"/>
  </stroke>
  <stroke id="678" atlas="0" sx="551" sy="149" w="18" h="16" x="222" y="55" layer="0" colour="#B9B2A8" size="10.76">
    <point x="232.5" y="63.5" pressure="0.91"/>
    <point x="229.82" y="63.28" pressure="0.91"/>
  </stroke>
  <stroke id="679" atlas="0" sx="1962" sy="0" w="17" h="18" x="227" y="142" layer="0" colour="#908C86" size="10.76">
    <point x="234.5" y="152.5" pressure="0.91"/>
    <point x="235.85" y="150.17" pressure="0.91"/>
  </stroke>
  <stroke id="680" atlas="0" sx="958" sy="166" w="11" h="15" x="309" y="180" layer="0" colour="#050505" size="10.76">
    <point x="316.5" y="187.5" pressure="0.91"/>
    <point x="319.19" y="187.5" pressure="0.91"/>
  </stroke>
  <stroke id="681" atlas="0" sx="714" sy="57" w="16" h="18" x="25" y="98" layer="0" colour="#7A0B27" size="10.76">
    <point x="32.5" y="105.5" pressure="0.91"/>
    <point x="32.82" y="108.17" pressure="0.91"/>
  </stroke>
  <stroke id="682" atlas="0" sx="731" sy="57" w="16" h="18" x="40" y="128" layer="0" colour="#851023" size="10.76">
    <point x="47.5" y="135.5" pressure="0.91"/>
    <point x="47.96" y="138.15" pressure="0.91"/>
  </stroke>
  <stroke id="683" atlas="0" sx="1393" sy="166" w="17" h="12" x="285" y="228" layer="0" colour="#ABA6A4" size="10.76">
    <point x="294.5" y="238.5" pressure="0.91"/>
    <point x="293.29" y="236.1" pressure="0.91"/>
  </stroke>
  <stroke id="684" atlas="0" sx="570" sy="149" w="18" h="16" x="214" y="108" layer="0" colour="#EDDFDC" size="10.76">
    <point x="221.5" y="116.5" pressure="0.91"/>
    <point x="224.17" y="116.19" pressure="0.91"/>
  </stroke>
  <stroke id="685" atlas="0" sx="531" sy="166" w="18" h="15" x="268" y="130" layer="0" colour="#B4B4BD" size="10.76">
    <point x="275.5" y="137.5" pressure="0.91"/>
    <point x="278.19" y="137.51" pressure="0.91"/>
  </stroke>
  <stroke id="686" atlas="0" sx="748" sy="57" w="16" h="18" x="43" y="86" layer="0" colour="#958C86" size="10.76">
    <point x="50.5" y="93.5" pressure="0.91"/>
    <point x="51.14" y="96.11" pressure="0.91"/>
  </stroke>
  <stroke id="687" atlas="0" sx="765" sy="57" w="16" h="18" x="13" y="35" layer="0" colour="#6B685F" size="10.76">
    <point x="20.5" y="42.5" pressure="0.91"/>
    <point x="21.5" y="45.0" pressure="0.91"/>
  </stroke>
  <stroke id="688" atlas="0" sx="782" sy="57" w="16" h="18" x="48" y="126" layer="0" colour="#9E3C29" size="10.76">
    <point x="55.5" y="133.5" pressure="0.91"/>
    <point x="55.93" y="136.16" pressure="0.91"/>
  </stroke>
  <stroke id="689" atlas="0" sx="52" sy="166" w="16" h="16" x="302" y="224" layer="0" colour="#000000" size="10.76">
    <point x="309.5" y="234.5" pressure="0.91"/>
    <point x="310.09" y="231.88" pressure="0.91"/>
  </stroke>
  <stroke id="690" atlas="0" sx="1980" sy="0" w="17" h="18" x="230" y="51" layer="0" colour="#D3CBCC" size="10.76">
    <point x="237.5" y="58.5" pressure="0.91"/>
    <point x="238.73" y="60.89" pressure="0.91"/>
  </stroke>
  <stroke id="691" atlas="0" sx="799" sy="57" w="16" h="18" x="120" y="17" layer="0" colour="#827044" size="10.76">
    <point x="128.5" y="24.5" pressure="0.91"/>
    <point x="128.16" y="27.17" pressure="0.91"/>
  </stroke>
  <stroke id="692" atlas="0" sx="1292" sy="95" w="18" h="17" x="273" y="80" layer="0" colour="#7D7875" size="10.76">
    <point x="280.5" y="89.5" pressure="0.91"/>
    <point x="282.75" y="88.03" pressure="0.91"/>
  </stroke>
  <stroke id="693" atlas="0" sx="589" sy="149" w="18" h="16" x="246" y="103" layer="0" colour="#8A8881" size="10.76">
    <point x="256.5" y="111.5" pressure="0.91"/>
    <point x="254.0" y="110.5" pressure="0.91"/>
  </stroke>
  <stroke id="694" atlas="0" sx="816" sy="57" w="16" h="18" x="51" y="118" layer="0" colour="#957C77" size="10.76">
    <point x="58.5" y="125.5" pressure="0.91"/>
    <point x="59.28" y="128.07" pressure="0.91"/>
  </stroke>
  <stroke id="695" atlas="0" sx="1390" sy="196" w="18" h="9" x="80" y="231" layer="0" colour="#604774" size="10.76">
    <point x="87.5" y="238.5" pressure="0.91"/>
    <point x="90.02" y="239.43" pressure="0.91"/>
  </stroke>
  <stroke id="696" atlas="0" sx="1583" sy="113" w="17" h="17" x="264" y="109" layer="0" colour="#818078" size="10.76">
    <point x="273.5" y="116.5" pressure="0.91"/>
    <point x="271.54" y="118.34" pressure="0.91"/>
  </stroke>
  <stroke id="697" atlas="0" sx="1998" sy="0" w="17" h="18" x="93" y="28" layer="0" colour="#665F43" size="10.76">
    <point x="100.5" y="38.5" pressure="0.91"/>
    <point x="101.92" y="36.22" pressure="0.91"/>
  </stroke>
  <stroke id="698" atlas="0" sx="608" sy="149" w="18" h="16" x="132" y="106" layer="0" colour="#8E7E5F" size="10.76">
    <point x="139.5" y="114.5" pressure="0.91"/>
    <point x="142.09" y="113.77" pressure="0.91"/>
  </stroke>
  <stroke id="699" atlas="0" sx="1311" sy="95" w="18" h="17" x="62" y="75" layer="0" colour="#E2D5D0" size="10.76">
    <point x="72.5" y="82.5" pressure="0.91"/>
    <point x="70.34" y="84.1" pressure="0.91"/>
  </stroke>
  <stroke id="700" atlas="0" sx="1330" sy="95" w="18" h="17" x="173" y="204" layer="0" colour="#AC5448" size="10.76">
    <point x="183.5" y="211.5" pressure="0.91"/>
    <point x="181.22" y="212.93" pressure="0.91"/>
  </stroke>
  <stroke id="701" atlas="0" sx="1070" sy="166" w="16" h="14" x="138" y="226" layer="0" colour="#961C17" size="10.76">
    <point x="145.5" y="233.5" pressure="0.91"/>
    <point x="145.77" y="236.18" pressure="0.91"/>
  </stroke>
  <stroke id="702" atlas="0" sx="1349" sy="95" w="18" h="17" x="29" y="61" layer="0" colour="#A9A09A" size="10.76">
    <point x="39.5" y="70.5" pressure="0.91"/>
    <point x="37.36" y="68.87" pressure="0.91"/>
  </stroke>
  <stroke id="703" atlas="0" sx="833" sy="57" w="16" h="18" x="163" y="218" layer="0" colour="#925B4C" size="10.76">
    <point x="171.5" y="228.5" pressure="0.91"/>
    <point x="171.32" y="225.82" pressure="0.91"/>
  </stroke>
  <stroke id="704" atlas="0" sx="2016" sy="0" w="17" h="18" x="82" y="126" layer="0" colour="#968C8A" size="10.76">
    <point x="89.5" y="133.5" pressure="0.91"/>
    <point x="91.09" y="135.67" pressure="0.91"/>
  </stroke>
  <stroke id="705" atlas="0" sx="1368" sy="95" w="18" h="17" x="73" y="111" layer="0" colour="#685F61" size="10.76">
    <point x="83.5" y="120.5" pressure="0.91"/>
    <point x="81.16" y="119.18" pressure="0.91"/>
  </stroke>
  <stroke id="706" atlas="0" sx="850" sy="57" w="16" h="18" x="59" y="135" layer="0" colour="#DE855A" size="10.76">
    <point x="66.5" y="145.5" pressure="0.91"/>
    <point x="67.41" y="142.97" pressure="0.91"/>
  </stroke>
  <stroke id="707" atlas="0" sx="1387" sy="95" w="18" h="17" x="79" y="60" layer="0" colour="#D8CECB" size="10.76">
    <point x="89.5" y="67.5" pressure="0.91"/>
    <point x="87.41" y="69.19" pressure="0.91"/>
  </stroke>
  <stroke id="708" atlas="0" sx="0" sy="19" w="17" h="18" x="158" y="34" layer="0" colour="#63511D" size="10.76">
    <point x="165.5" y="44.5" pressure="0.91"/>
    <point x="166.61" y="42.05" pressure="0.91"/>
  </stroke>
  <stroke id="709" atlas="0" sx="627" sy="149" w="18" h="16" x="110" y="0" layer="0" colour="#A9A49F" size="10.76">
    <point x="117.5" y="7.5" pressure="0.91"/>
    <point x="120.19" y="7.58" pressure="0.91"/>
  </stroke>
  <stroke id="710" atlas="0" sx="1406" sy="95" w="18" h="17" x="21" y="159" layer="0" colour="#D7B8A5" size="10.76">
    <point x="28.5" y="166.5" pressure="0.91"/>
    <point x="30.59" y="168.19" pressure="0.91"/>
  </stroke>
  <stroke id="711" atlas="0" sx="1425" sy="95" w="18" h="17" x="161" y="107" layer="0" colour="#91888B" size="10.76">
    <point x="168.5" y="114.5" pressure="0.91"/>
    <point x="170.61" y="116.17" pressure="0.91"/>
  </stroke>
  <stroke id="712" atlas="0" sx="18" sy="19" w="17" h="18" x="208" y="187" layer="0" colour="#D46939" size="10.76">
    <point x="215.5" y="194.5" pressure="0.91"/>
    <point x="216.61" y="196.95" pressure="0.91"/>
  </stroke>
  <stroke id="713" atlas="0" sx="36" sy="19" w="17" h="18" x="112" y="65" layer="0" colour="#FFE3CB" size="10.76">
    <point x="121.5" y="72.5" pressure="0.91"/>
    <point x="120.43" y="74.97" pressure="0.91"/>
  </stroke>
  <stroke id="714" atlas="0" sx="646" sy="149" w="18" h="16" x="138" y="159" layer="0" colour="#6D6669" size="10.76">
    <point x="145.5" y="166.5" pressure="0.91"/>
    <point x="148.18" y="166.77" pressure="0.91"/>
  </stroke>
  <stroke id="715" atlas="0" sx="867" sy="57" w="16" h="18" x="48" y="148" layer="0" colour="#FF8363" size="10.76">
    <point x="55.5" y="158.5" pressure="0.91"/>
    <point x="56.17" y="155.9" pressure="0.91"/>
  </stroke>
  <stroke id="716" atlas="0" sx="1444" sy="95" w="18" h="17" x="290" y="104" layer="0" colour="#9C948F" size="10.76">
    <point x="297.5" y="113.5" pressure="0.91"/>
    <point x="299.56" y="111.77" pressure="0.91"/>
  </stroke>
  <stroke id="717" atlas="0" sx="54" sy="19" w="17" h="18" x="86" y="180" layer="0" colour="#E57941" size="10.76">
    <point x="95.5" y="190.5" pressure="0.91"/>
    <point x="93.88" y="188.35" pressure="0.91"/>
  </stroke>
  <stroke id="718" atlas="0" sx="884" sy="57" w="16" h="18" x="279" y="117" layer="0" colour="#BFB9AE" size="10.76">
    <point x="286.5" y="124.5" pressure="0.91"/>
    <point x="286.9" y="127.16" pressure="0.91"/>
  </stroke>
  <stroke id="719" atlas="0" sx="1601" sy="113" w="17" h="17" x="286" y="8" layer="0" colour="#87817C" size="10.76">
    <point x="295.5" y="17.5" pressure="0.91"/>
    <point x="293.59" y="15.6" pressure="0.91"/>
  </stroke>
  <stroke id="720" atlas="0" sx="72" sy="19" w="17" h="18" x="102" y="140" layer="0" colour="#494542" size="10.76">
    <point x="111.5" y="150.5" pressure="0.91"/>
    <point x="110.12" y="148.19" pressure="0.91"/>
  </stroke>
  <stroke id="721" atlas="0" sx="1463" sy="95" w="18" h="17" x="269" y="201" layer="0" colour="#000000" size="10.76">
    <point x="279.5" y="210.5" pressure="0.91"/>
    <point x="277.35" y="208.89" pressure="0.91"/>
  </stroke>
  <stroke id="722" atlas="0" sx="1087" sy="166" w="16" h="14" x="254" y="0" layer="0" colour="#775E05" size="10.76">
    <point x="261.5" y="6.5" pressure="0.91"/>
    <point x="261.92" y="3.84" pressure="0.91"/>
  </stroke>
  <stroke id="723" atlas="0" sx="1482" sy="95" w="18" h="17" x="99" y="175" layer="0" colour="#EF934A" size="10.76">
    <point x="109.5" y="184.5" pressure="0.91"/>
    <point x="107.16" y="183.17" pressure="0.91"/>
  </stroke>
  <stroke id="724" atlas="0" sx="90" sy="19" w="17" h="18" x="150" y="208" layer="0" colour="#B1A697" size="10.76">
    <point x="159.5" y="215.5" pressure="0.91"/>
    <point x="158.34" y="217.93" pressure="0.91"/>
  </stroke>
  <stroke id="725" atlas="0" sx="550" sy="166" w="18" h="15" x="292" y="182" layer="0" colour="#191919" size="10.76">
    <point x="299.5" y="189.5" pressure="0.91"/>
    <point x="302.19" y="189.5" pressure="0.91"/>
  </stroke>
  <stroke id="726" atlas="0" sx="1211" sy="76" w="9" h="18" x="311" y="119" layer="0" colour="#A39F93" size="10.76">
    <point x="318.5" y="129.5" pressure="0.91"/>
    <point x="319.99" y="127.41" pressure="0.91"/>
  </stroke>
  <stroke id="727" atlas="0" sx="131" sy="166" w="13" h="16" x="0" y="126" layer="0" colour="#BFABAC" size="10.76">
    <point x="2.5" y="133.5" pressure="0.91"/>
    <point x="5.0" y="134.49" pressure="0.91"/>
  </stroke>
  <stroke id="728" atlas="0" sx="901" sy="57" w="16" h="18" x="50" y="207" layer="0" colour="#CE883F" size="10.76">
    <point x="57.5" y="217.5" pressure="0.91"/>
    <point x="58.46" y="214.99" pressure="0.91"/>
  </stroke>
  <stroke id="729" atlas="0" sx="1086" sy="76" w="13" h="18" x="307" y="147" layer="0" colour="#948887" size="10.76">
    <point x="314.5" y="157.5" pressure="0.91"/>
    <point x="314.53" y="154.81" pressure="0.91"/>
  </stroke>
  <stroke id="730" atlas="0" sx="1100" sy="76" w="13" h="18" x="0" y="189" layer="0" colour="#B998A6" size="10.76">
    <point x="5.5" y="199.5" pressure="0.91"/>
    <point x="4.19" y="197.15" pressure="0.91"/>
  </stroke>
  <stroke id="731" atlas="0" sx="155" sy="131" w="12" h="17" x="0" y="133" layer="0" colour="#B85D58" size="10.76">
    <point x="1.5" y="140.5" pressure="0.91"/>
    <point x="3.71" y="142.04" pressure="0.91"/>
  </stroke>
  <stroke id="732" atlas="0" sx="1501" sy="95" w="18" h="17" x="302" y="35" layer="0" colour="#9B9B9D" size="10.76">
    <point x="312.5" y="44.5" pressure="0.91"/>
    <point x="310.21" y="43.08" pressure="0.91"/>
  </stroke>
  <stroke id="733" atlas="0" sx="108" sy="19" w="17" h="18" x="236" y="118" layer="0" colour="#FAF6FF" size="10.76">
    <point x="243.5" y="128.5" pressure="0.91"/>
    <point x="244.55" y="126.02" pressure="0.91"/>
  </stroke>
  <stroke id="734" atlas="0" sx="1520" sy="95" w="18" h="17" x="168" y="170" layer="0" colour="#6F1011" size="10.76">
    <point x="178.5" y="177.5" pressure="0.91"/>
    <point x="176.12" y="178.75" pressure="0.91"/>
  </stroke>
  <stroke id="735" atlas="0" sx="665" sy="149" w="18" h="16" x="214" y="215" layer="0" colour="#8C3C38" size="10.76">
    <point x="221.5" y="222.5" pressure="0.91"/>
    <point x="224.17" y="222.86" pressure="0.91"/>
  </stroke>
  <stroke id="736" atlas="0" sx="918" sy="57" w="16" h="18" x="234" y="26" layer="0" colour="#BCB7B6" size="10.76">
    <point x="242.5" y="36.5" pressure="0.91"/>
    <point x="241.9" y="33.88" pressure="0.91"/>
  </stroke>
  <stroke id="737" atlas="0" sx="935" sy="57" w="16" h="18" x="207" y="107" layer="0" colour="#EDE2E0" size="10.76">
    <point x="215.5" y="117.5" pressure="0.91"/>
    <point x="215.01" y="114.85" pressure="0.91"/>
  </stroke>
  <stroke id="738" atlas="0" sx="1619" sy="113" w="17" h="17" x="255" y="64" layer="0" colour="#502B05" size="10.76">
    <point x="262.5" y="71.5" pressure="0.91"/>
    <point x="264.36" y="73.44" pressure="0.91"/>
  </stroke>
  <stroke id="739" atlas="0" sx="684" sy="149" w="18" h="16" x="180" y="14" layer="0" colour="#BAAEAD" size="10.76">
    <point x="190.5" y="22.5" pressure="0.91"/>
    <point x="187.84" y="22.11" pressure="0.91"/>
  </stroke>
  <stroke id="740" atlas="0" sx="569" sy="166" w="18" h="15" x="278" y="182" layer="0" colour="#000000" size="10.76">
    <point x="285.5" y="189.5" pressure="0.91"/>
    <point x="288.19" y="189.5" pressure="0.91"/>
  </stroke>
  <stroke id="741" atlas="0" sx="952" sy="57" w="16" h="18" x="201" y="119" layer="0" colour="#D2CECE" size="10.76">
    <point x="209.5" y="129.5" pressure="0.91"/>
    <point x="208.59" y="126.97" pressure="0.91"/>
  </stroke>
  <stroke id="742" atlas="0" sx="969" sy="57" w="16" h="18" x="184" y="197" layer="0" colour="#DD3A43" size="10.76">
    <point x="191.5" y="204.5" pressure="0.91"/>
    <point x="192.21" y="207.09" pressure="0.91"/>
  </stroke>
  <stroke id="743" atlas="0" sx="1539" sy="95" w="18" h="17" x="101" y="1" layer="0" colour="#C6BDBA" size="10.76">
    <point x="111.5" y="10.5" pressure="0.91"/>
    <point x="109.24" y="9.04" pressure="0.91"/>
  </stroke>
  <stroke id="744" atlas="0" sx="1558" sy="95" w="18" h="17" x="231" y="220" layer="0" colour="#C3C2C0" size="10.76">
    <point x="238.5" y="227.5" pressure="0.91"/>
    <point x="240.68" y="229.08" pressure="0.91"/>
  </stroke>
  <stroke id="745" atlas="0" sx="703" sy="149" w="18" h="16" x="116" y="140" layer="0" colour="#000000" size="10.76">
    <point x="126.5" y="147.5" pressure="0.91"/>
    <point x="123.93" y="148.29" pressure="0.91"/>
  </stroke>
  <stroke id="746" atlas="0" sx="126" sy="19" w="17" h="18" x="215" y="129" layer="0" colour="#BFBCC0" size="10.76">
    <point x="224.5" y="139.5" pressure="0.91"/>
    <point x="223.18" y="137.15" pressure="0.91"/>
  </stroke>
  <stroke id="747" atlas="0" sx="1577" sy="95" w="18" h="17" x="220" y="61" layer="0" colour="#DFD3C9" size="10.76">
    <point x="227.5" y="68.5" pressure="0.91"/>
    <point x="229.57" y="70.22" pressure="0.91"/>
  </stroke>
  <stroke id="748" atlas="0" sx="1637" sy="113" w="17" h="17" x="58" y="217" layer="0" colour="#F95F3E" size="10.76">
    <point x="65.5" y="226.5" pressure="0.91"/>
    <point x="67.39" y="224.59" pressure="0.91"/>
  </stroke>
  <stroke id="749" atlas="0" sx="986" sy="57" w="16" h="18" x="236" y="87" layer="0" colour="#E5E3EA" size="10.76">
    <point x="244.5" y="97.5" pressure="0.91"/>
    <point x="244.45" y="94.81" pressure="0.91"/>
  </stroke>
  <stroke id="750" atlas="0" sx="1596" sy="95" w="18" h="17" x="163" y="16" layer="0" colour="#8F7C4F" size="10.76">
    <point x="170.5" y="23.5" pressure="0.91"/>
    <point x="172.6" y="25.18" pressure="0.91"/>
  </stroke>
  <stroke id="751" atlas="0" sx="1655" sy="113" w="17" h="17" x="104" y="186" layer="0" colour="#F26A42" size="10.76">
    <point x="111.5" y="193.5" pressure="0.91"/>
    <point x="113.5" y="195.3" pressure="0.91"/>
  </stroke>
  <stroke id="752" atlas="0" sx="1483" sy="196" w="17" h="9" x="273" y="0" layer="0" colour="#A99D98" size="10.76">
    <point x="282.5" y="1.5" pressure="0.91"/>
    <point x="280.75" y="0.0" pressure="0.91"/>
  </stroke>
  <stroke id="753" atlas="0" sx="144" sy="19" w="17" h="18" x="69" y="109" layer="0" colour="#6A6362" size="10.76">
    <point x="76.5" y="119.5" pressure="0.91"/>
    <point x="78.17" y="117.39" pressure="0.91"/>
  </stroke>
  <stroke id="754" atlas="0" sx="1003" sy="57" w="16" h="18" x="262" y="5" layer="0" colour="#443526" size="10.76">
    <point x="269.5" y="12.5" pressure="0.91"/>
    <point x="270.43" y="15.02" pressure="0.91"/>
  </stroke>
  <stroke id="755" atlas="0" sx="1615" sy="95" w="18" h="17" x="219" y="31" layer="0" colour="#D1BFBC" size="10.76">
    <point x="226.5" y="38.5" pressure="0.91"/>
    <point x="228.59" y="40.19" pressure="0.91"/>
  </stroke>
  <stroke id="756" atlas="0" sx="162" sy="19" w="17" h="18" x="100" y="31" layer="0" colour="#6E5435" size="10.76">
    <point x="109.5" y="38.5" pressure="0.91"/>
    <point x="108.22" y="40.86" pressure="0.91"/>
  </stroke>
  <stroke id="757" atlas="0" sx="1634" sy="95" w="18" h="17" x="248" y="31" layer="0" colour="#55331F" size="10.76">
    <point x="255.5" y="40.5" pressure="0.91"/>
    <point x="257.95" y="39.39" pressure="0.91"/>
  </stroke>
  <stroke id="758" atlas="0" sx="588" sy="166" w="18" h="15" x="287" y="198" layer="0" colour="#000000" size="10.76">
    <point x="294.5" y="205.5" pressure="0.91"/>
    <point x="297.19" y="205.5" pressure="0.91"/>
  </stroke>
  <stroke id="759" atlas="0" sx="180" sy="19" w="17" h="18" x="19" y="75" layer="0" colour="#6D1710" size="10.76">
    <point x="26.5" y="82.5" pressure="0.91"/>
    <point x="27.7" y="84.91" pressure="0.91"/>
  </stroke>
  <stroke id="760" atlas="0" sx="607" sy="166" w="18" h="15" x="297" y="206" layer="0" colour="#000000" size="10.76">
    <point x="304.5" y="213.5" pressure="0.91"/>
    <point x="307.19" y="213.5" pressure="0.91"/>
  </stroke>
  <stroke id="761" atlas="0" sx="1020" sy="57" w="16" h="18" x="292" y="21" layer="0" colour="#C7C2C2" size="10.76">
    <point x="299.5" y="31.5" pressure="0.91"/>
    <point x="300.02" y="28.86" pressure="0.91"/>
  </stroke>
  <stroke id="762" atlas="0" sx="1037" sy="57" w="16" h="18" x="59" y="37" layer="0" colour="#9D988D" size="10.76">
    <point x="66.5" y="44.5" pressure="0.91"/>
    <point x="66.86" y="47.17" pressure="0.91"/>
  </stroke>
  <stroke id="763" atlas="0" sx="722" sy="149" w="18" h="16" x="60" y="193" layer="0" colour="#FF835E" size="10.76">
    <point x="67.5" y="200.5" pressure="0.91"/>
    <point x="70.12" y="201.12" pressure="0.91"/>
  </stroke>
  <stroke id="764" atlas="0" sx="1673" sy="113" w="17" h="17" x="131" y="200" layer="0" colour="#AE742F" size="10.76">
    <point x="140.5" y="209.5" pressure="0.91"/>
    <point x="138.69" y="207.51" pressure="0.91"/>
  </stroke>
  <stroke id="765" atlas="0" sx="198" sy="19" w="17" h="18" x="33" y="83" layer="0" colour="#A8777B" size="10.76">
    <point x="40.5" y="90.5" pressure="0.91"/>
    <point x="42.07" y="92.69" pressure="0.91"/>
  </stroke>
  <stroke id="766" atlas="0" sx="216" sy="19" w="17" h="18" x="181" y="126" layer="0" colour="#E1D4D3" size="10.76">
    <point x="188.5" y="133.5" pressure="0.91"/>
    <point x="189.91" y="135.79" pressure="0.91"/>
  </stroke>
  <stroke id="767" atlas="0" sx="1691" sy="113" w="17" h="17" x="205" y="49" layer="0" colour="#D8C8C2" size="10.76">
    <point x="212.5" y="58.5" pressure="0.91"/>
    <point x="214.39" y="56.58" pressure="0.91"/>
  </stroke>
  <stroke id="768" atlas="0" sx="867" sy="166" w="16" h="15" x="64" y="0" layer="0" colour="#BDB7B0" size="10.76">
    <point x="72.5" y="7.5" pressure="0.91"/>
    <point x="72.39" y="4.81" pressure="0.91"/>
  </stroke>
  <stroke id="769" atlas="0" sx="1054" sy="57" w="16" h="18" x="193" y="199" layer="0" colour="#E69A43" size="10.76">
    <point x="201.5" y="206.5" pressure="0.91"/>
    <point x="201.37" y="209.19" pressure="0.91"/>
  </stroke>
  <stroke id="770" atlas="0" sx="1071" sy="57" w="16" h="18" x="106" y="41" layer="0" colour="#574B25" size="10.76">
    <point x="113.5" y="48.5" pressure="0.91"/>
    <point x="114.23" y="51.09" pressure="0.91"/>
  </stroke>
  <stroke id="771" atlas="0" sx="741" sy="149" w="18" h="16" x="36" y="153" layer="0" colour="#EC6357" size="10.76">
    <point x="43.5" y="160.5" pressure="0.91"/>
    <point x="46.18" y="160.69" pressure="0.91"/>
  </stroke>
  <stroke id="772" atlas="0" sx="884" sy="166" w="16" h="15" x="84" y="0" layer="0" colour="#B3A8A8" size="10.76">
    <point x="92.5" y="4.5" pressure="0.91"/>
    <point x="91.6" y="7.04" pressure="0.91"/>
  </stroke>
  <stroke id="773" atlas="0" sx="234" sy="19" w="17" h="18" x="176" y="66" layer="0" colour="#BDB3A9" size="10.76">
    <point x="185.5" y="73.5" pressure="0.91"/>
    <point x="183.76" y="75.55" pressure="0.91"/>
  </stroke>
  <stroke id="774" atlas="0" sx="1088" sy="57" w="16" h="18" x="291" y="114" layer="0" colour="#D6D1C1" size="10.76">
    <point x="299.5" y="124.5" pressure="0.91"/>
    <point x="298.84" y="121.89" pressure="0.91"/>
  </stroke>
  <stroke id="775" atlas="0" sx="1105" sy="57" w="16" h="18" x="268" y="49" layer="0" colour="#ECE8E6" size="10.76">
    <point x="275.5" y="56.5" pressure="0.91"/>
    <point x="275.76" y="59.18" pressure="0.91"/>
  </stroke>
  <stroke id="776" atlas="0" sx="626" sy="166" w="18" h="15" x="295" y="197" layer="0" colour="#0F0F0F" size="10.76">
    <point x="302.5" y="204.5" pressure="0.91"/>
    <point x="305.19" y="204.5" pressure="0.91"/>
  </stroke>
  <stroke id="777" atlas="0" sx="760" sy="149" w="18" h="16" x="293" y="165" layer="0" colour="#1A1817" size="10.76">
    <point x="300.5" y="173.5" pressure="0.91"/>
    <point x="303.18" y="173.28" pressure="0.91"/>
  </stroke>
  <stroke id="778" atlas="0" sx="1122" sy="57" w="16" h="18" x="137" y="73" layer="0" colour="#C2AB7B" size="10.76">
    <point x="145.5" y="83.5" pressure="0.91"/>
    <point x="144.97" y="80.86" pressure="0.91"/>
  </stroke>
  <stroke id="779" atlas="0" sx="1653" sy="95" w="18" h="17" x="114" y="174" layer="0" colour="#69231A" size="10.76">
    <point x="124.5" y="183.5" pressure="0.91"/>
    <point x="122.06" y="182.37" pressure="0.91"/>
  </stroke>
  <stroke id="780" atlas="0" sx="1139" sy="57" w="16" h="18" x="228" y="72" layer="0" colour="#D5CFCF" size="10.76">
    <point x="236.5" y="79.5" pressure="0.91"/>
    <point x="235.97" y="82.14" pressure="0.91"/>
  </stroke>
  <stroke id="781" atlas="0" sx="1156" sy="57" w="16" h="18" x="102" y="58" layer="0" colour="#603827" size="10.76">
    <point x="110.5" y="65.5" pressure="0.91"/>
    <point x="110.23" y="68.18" pressure="0.91"/>
  </stroke>
  <stroke id="782" atlas="0" sx="1173" sy="57" w="16" h="18" x="177" y="132" layer="0" colour="#655C5F" size="10.76">
    <point x="184.5" y="139.5" pressure="0.91"/>
    <point x="185.34" y="142.06" pressure="0.91"/>
  </stroke>
  <stroke id="783" atlas="0" sx="1709" sy="113" w="17" h="17" x="159" y="141" layer="0" colour="#2B2A2B" size="10.76">
    <point x="168.5" y="148.5" pressure="0.91"/>
    <point x="166.58" y="150.38" pressure="0.91"/>
  </stroke>
  <stroke id="784" atlas="0" sx="1727" sy="113" w="17" h="17" x="81" y="75" layer="0" colour="#E7E1D9" size="10.76">
    <point x="90.5" y="82.5" pressure="0.91"/>
    <point x="88.56" y="84.37" pressure="0.91"/>
  </stroke>
  <stroke id="785" atlas="0" sx="779" sy="149" w="18" h="16" x="266" y="177" layer="0" colour="#222222" size="10.76">
    <point x="273.5" y="185.5" pressure="0.91"/>
    <point x="276.18" y="185.22" pressure="0.91"/>
  </stroke>
  <stroke id="786" atlas="0" sx="1190" sy="57" w="16" h="18" x="58" y="56" layer="0" colour="#BDB3AF" size="10.76">
    <point x="66.5" y="63.5" pressure="0.91"/>
    <point x="65.59" y="66.03" pressure="0.91"/>
  </stroke>
  <stroke id="787" atlas="0" sx="1207" sy="57" w="16" h="18" x="56" y="156" layer="0" colour="#FF8652" size="10.76">
    <point x="64.5" y="166.5" pressure="0.91"/>
    <point x="64.32" y="163.82" pressure="0.91"/>
  </stroke>
  <stroke id="788" atlas="0" sx="1224" sy="57" w="16" h="18" x="32" y="24" layer="0" colour="#D5CEBF" size="10.76">
    <point x="39.5" y="31.5" pressure="0.91"/>
    <point x="40.41" y="34.03" pressure="0.91"/>
  </stroke>
  <stroke id="789" atlas="0" sx="645" sy="166" w="18" h="15" x="274" y="189" layer="0" colour="#000000" size="10.76">
    <point x="281.5" y="196.5" pressure="0.91"/>
    <point x="284.19" y="196.5" pressure="0.91"/>
  </stroke>
  <stroke id="790" atlas="0" sx="798" sy="149" w="18" h="16" x="42" y="151" layer="0" colour="#FF6A62" size="10.76">
    <point x="49.5" y="158.5" pressure="0.91"/>
    <point x="52.11" y="159.16" pressure="0.91"/>
  </stroke>
  <stroke id="791" atlas="0" sx="1672" sy="95" w="18" h="17" x="287" y="215" layer="0" colour="#181818" size="10.76">
    <point x="297.5" y="224.5" pressure="0.91"/>
    <point x="295.38" y="222.84" pressure="0.91"/>
  </stroke>
  <stroke id="792" atlas="0" sx="1745" sy="113" w="17" h="17" x="42" y="214" layer="0" colour="#D57348" size="10.76">
    <point x="49.5" y="223.5" pressure="0.91"/>
    <point x="51.43" y="221.62" pressure="0.91"/>
  </stroke>
  <stroke id="793" atlas="0" sx="817" sy="149" w="18" h="16" x="48" y="46" layer="0" colour="#ADA69B" size="10.76">
    <point x="58.5" y="53.5" pressure="0.91"/>
    <point x="55.81" y="53.57" pressure="0.91"/>
  </stroke>
  <stroke id="794" atlas="0" sx="836" sy="149" w="18" h="16" x="201" y="64" layer="0" colour="#BFB5AC" size="10.76">
    <point x="211.5" y="71.5" pressure="0.91"/>
    <point x="208.88" y="72.1" pressure="0.91"/>
  </stroke>
  <stroke id="795" atlas="0" sx="252" sy="19" w="17" h="18" x="69" y="180" layer="0" colour="#EA7A41" size="10.76">
    <point x="76.5" y="187.5" pressure="0.91"/>
    <point x="77.76" y="189.88" pressure="0.91"/>
  </stroke>
  <stroke id="796" atlas="0" sx="270" sy="19" w="17" h="18" x="295" y="129" layer="0" colour="#CDC2B9" size="10.76">
    <point x="302.5" y="139.5" pressure="0.91"/>
    <point x="303.93" y="137.22" pressure="0.91"/>
  </stroke>
  <stroke id="797" atlas="0" sx="1241" sy="57" w="16" h="18" x="25" y="209" layer="0" colour="#E08854" size="10.76">
    <point x="32.5" y="219.5" pressure="0.91"/>
    <point x="32.6" y="216.81" pressure="0.91"/>
  </stroke>
  <stroke id="798" atlas="0" sx="1258" sy="57" w="16" h="18" x="153" y="20" layer="0" colour="#644F37" size="10.76">
    <point x="161.5" y="30.5" pressure="0.91"/>
    <point x="161.21" y="27.83" pressure="0.91"/>
  </stroke>
  <stroke id="799" atlas="0" sx="1275" sy="57" w="16" h="18" x="175" y="49" layer="0" colour="#433218" size="10.76">
    <point x="183.5" y="56.5" pressure="0.91"/>
    <point x="183.48" y="59.19" pressure="0.91"/>
  </stroke>
  <stroke id="800" atlas="0" sx="1691" sy="95" w="18" h="17" x="98" y="119" layer="0" colour="#201C11" size="10.76">
    <point x="108.5" y="128.5" pressure="0.91"/>
    <point x="106.11" y="127.27" pressure="0.91"/>
  </stroke>
  <stroke id="801" atlas="0" sx="1292" sy="57" w="16" h="18" x="179" y="98" layer="0" colour="#EAE2DD" size="10.76">
    <point x="186.5" y="105.5" pressure="0.91"/>
    <point x="187.45" y="108.02" pressure="0.91"/>
  </stroke>
  <stroke id="802" atlas="0" sx="1309" sy="57" w="16" h="18" x="213" y="63" layer="0" colour="#CABEB7" size="10.76">
    <point x="220.5" y="70.5" pressure="0.91"/>
    <point x="221.35" y="73.05" pressure="0.91"/>
  </stroke>
  <stroke id="803" atlas="0" sx="855" sy="149" w="18" h="16" x="212" y="136" layer="0" colour="#B8B8BB" size="10.76">
    <point x="222.5" y="144.5" pressure="0.91"/>
    <point x="219.98" y="143.55" pressure="0.91"/>
  </stroke>
  <stroke id="804" atlas="0" sx="874" sy="149" w="18" h="16" x="222" y="128" layer="0" colour="#C7C2C7" size="10.76">
    <point x="229.5" y="136.5" pressure="0.91"/>
    <point x="232.14" y="135.97" pressure="0.91"/>
  </stroke>
  <stroke id="805" atlas="0" sx="1326" sy="57" w="16" h="18" x="224" y="9" layer="0" colour="#E3D5D4" size="10.76">
    <point x="232.5" y="16.5" pressure="0.91"/>
    <point x="232.02" y="19.15" pressure="0.91"/>
  </stroke>
  <stroke id="806" atlas="0" sx="288" sy="19" w="17" h="18" x="162" y="82" layer="0" colour="#ECE2DC" size="10.76">
    <point x="171.5" y="89.5" pressure="0.91"/>
    <point x="169.72" y="91.52" pressure="0.91"/>
  </stroke>
  <stroke id="807" atlas="0" sx="1763" sy="113" w="17" h="17" x="277" y="128" layer="0" colour="#928D8C" size="10.76">
    <point x="284.5" y="135.5" pressure="0.91"/>
    <point x="286.43" y="137.37" pressure="0.91"/>
  </stroke>
  <stroke id="808" atlas="0" sx="1592" sy="183" w="16" h="11" x="27" y="229" layer="0" colour="#E28C51" size="10.76">
    <point x="34.5" y="239.5" pressure="0.91"/>
    <point x="35.2" y="236.9" pressure="0.91"/>
  </stroke>
  <stroke id="809" atlas="0" sx="1409" sy="196" w="18" h="9" x="173" y="0" layer="0" colour="#C0B8B8" size="10.76">
    <point x="180.5" y="1.5" pressure="0.91"/>
    <point x="182.94" y="0.36" pressure="0.91"/>
  </stroke>
  <stroke id="810" atlas="0" sx="1710" sy="95" w="18" h="17" x="230" y="211" layer="0" colour="#D1CAC9" size="10.76">
    <point x="240.5" y="218.5" pressure="0.91"/>
    <point x="238.17" y="219.85" pressure="0.91"/>
  </stroke>
  <stroke id="811" atlas="0" sx="893" sy="149" w="18" h="16" x="41" y="8" layer="0" colour="#918F8C" size="10.76">
    <point x="51.5" y="16.5" pressure="0.91"/>
    <point x="48.98" y="15.55" pressure="0.91"/>
  </stroke>
  <stroke id="812" atlas="0" sx="1781" sy="113" w="17" h="17" x="141" y="94" layer="0" colour="#9B7369" size="10.76">
    <point x="148.5" y="103.5" pressure="0.91"/>
    <point x="150.38" y="101.57" pressure="0.91"/>
  </stroke>
  <stroke id="813" atlas="0" sx="158" sy="166" w="12" h="16" x="308" y="0" layer="0" colour="#978F86" size="10.76">
    <point x="317.5" y="8.5" pressure="0.91"/>
    <point x="316.01" y="6.26" pressure="0.91"/>
  </stroke>
  <stroke id="814" atlas="0" sx="1799" sy="113" w="17" h="17" x="199" y="214" layer="0" colour="#B46B50" size="10.76">
    <point x="206.5" y="223.5" pressure="0.91"/>
    <point x="208.44" y="221.64" pressure="0.91"/>
  </stroke>
  <stroke id="815" atlas="0" sx="306" sy="19" w="17" h="18" x="286" y="43" layer="0" colour="#A4A2A5" size="10.76">
    <point x="295.5" y="53.5" pressure="0.91"/>
    <point x="294.33" y="51.08" pressure="0.91"/>
  </stroke>
  <stroke id="816" atlas="0" sx="1283" sy="166" w="18" h="12" x="183" y="228" layer="0" colour="#7D463E" size="10.76">
    <point x="190.5" y="236.5" pressure="0.91"/>
    <point x="193.14" y="235.97" pressure="0.91"/>
  </stroke>
  <stroke id="817" atlas="0" sx="912" sy="149" w="18" h="16" x="51" y="218" layer="0" colour="#D08438" size="10.76">
    <point x="58.5" y="226.5" pressure="0.91"/>
    <point x="61.05" y="225.64" pressure="0.91"/>
  </stroke>
  <stroke id="818" atlas="0" sx="1179" sy="76" w="10" h="18" x="310" y="87" layer="0" colour="#C1B9B8" size="10.76">
    <point x="318.5" y="97.5" pressure="0.91"/>
    <point x="317.92" y="94.87" pressure="0.91"/>
  </stroke>
  <stroke id="819" atlas="0" sx="1302" sy="166" w="18" h="12" x="238" y="228" layer="0" colour="#000000" size="10.76">
    <point x="245.5" y="236.5" pressure="0.91"/>
    <point x="248.16" y="236.1" pressure="0.91"/>
  </stroke>
  <stroke id="820" atlas="0" sx="324" sy="19" w="17" h="18" x="59" y="12" layer="0" colour="#9C968F" size="10.76">
    <point x="68.5" y="19.5" pressure="0.91"/>
    <point x="67.08" y="21.78" pressure="0.91"/>
  </stroke>
  <stroke id="821" atlas="0" sx="1343" sy="57" w="16" h="18" x="140" y="3" layer="0" colour="#9D9575" size="10.76">
    <point x="148.5" y="13.5" pressure="0.91"/>
    <point x="148.38" y="10.81" pressure="0.91"/>
  </stroke>
  <stroke id="822" atlas="0" sx="1360" sy="57" w="16" h="18" x="221" y="186" layer="0" colour="#856F69" size="10.76">
    <point x="228.5" y="196.5" pressure="0.91"/>
    <point x="228.64" y="193.81" pressure="0.91"/>
  </stroke>
  <stroke id="823" atlas="0" sx="1729" sy="95" w="18" h="17" x="68" y="118" layer="0" colour="#413834" size="10.76">
    <point x="75.5" y="127.5" pressure="0.91"/>
    <point x="77.58" y="125.79" pressure="0.91"/>
  </stroke>
  <stroke id="824" atlas="0" sx="1748" sy="95" w="18" h="17" x="71" y="195" layer="0" colour="#C13D33" size="10.76">
    <point x="78.5" y="202.5" pressure="0.91"/>
    <point x="80.97" y="203.57" pressure="0.91"/>
  </stroke>
  <stroke id="825" atlas="0" sx="931" sy="149" w="18" h="16" x="29" y="166" layer="0" colour="#C87648" size="10.76">
    <point x="36.5" y="174.5" pressure="0.91"/>
    <point x="39.19" y="174.48" pressure="0.91"/>
  </stroke>
  <stroke id="826" atlas="0" sx="1377" sy="57" w="16" h="18" x="248" y="127" layer="0" colour="#9E9996" size="10.76">
    <point x="255.5" y="137.5" pressure="0.91"/>
    <point x="256.45" y="134.98" pressure="0.91"/>
  </stroke>
  <stroke id="827" atlas="0" sx="342" sy="19" w="17" h="18" x="82" y="98" layer="0" colour="#000000" size="10.76">
    <point x="89.5" y="108.5" pressure="0.91"/>
    <point x="90.53" y="106.01" pressure="0.91"/>
  </stroke>
  <stroke id="828" atlas="0" sx="1767" sy="95" w="18" h="17" x="158" y="122" layer="0" colour="#000000" size="10.76">
    <point x="168.5" y="129.5" pressure="0.91"/>
    <point x="166.1" y="130.71" pressure="0.91"/>
  </stroke>
  <stroke id="829" atlas="0" sx="1786" sy="95" w="18" h="17" x="116" y="211" layer="0" colour="#D47B48" size="10.76">
    <point x="123.5" y="218.5" pressure="0.91"/>
    <point x="125.7" y="220.04" pressure="0.91"/>
  </stroke>
  <stroke id="830" atlas="0" sx="360" sy="19" w="17" h="18" x="19" y="26" layer="0" colour="#524862" size="10.76">
    <point x="28.5" y="36.5" pressure="0.91"/>
    <point x="26.96" y="34.29" pressure="0.91"/>
  </stroke>
  <stroke id="831" atlas="0" sx="1805" sy="95" w="18" h="17" x="294" y="219" layer="0" colour="#000000" size="10.76">
    <point x="304.5" y="228.5" pressure="0.91"/>
    <point x="302.48" y="226.73" pressure="0.91"/>
  </stroke>
  <stroke id="832" atlas="0" sx="1824" sy="95" w="18" h="17" x="115" y="5" layer="0" colour="#CFC5B3" size="10.76">
    <point x="122.5" y="14.5" pressure="0.91"/>
    <point x="124.89" y="13.26" pressure="0.91"/>
  </stroke>
  <stroke id="833" atlas="0" sx="950" sy="149" w="18" h="16" x="209" y="15" layer="0" colour="#E7DED5" size="10.76">
    <point x="216.5" y="23.5" pressure="0.91"/>
    <point x="219.05" y="22.63" pressure="0.91"/>
  </stroke>
  <stroke id="834" atlas="0" sx="0" sy="166" w="17" h="16" x="303" y="177" layer="0" colour="#000000" size="10.76">
    <point x="310.5" y="185.5" pressure="0.91"/>
    <point x="313.01" y="184.54" pressure="0.91"/>
  </stroke>
  <stroke id="835" atlas="0" sx="1843" sy="95" w="18" h="17" x="120" y="67" layer="0" colour="#D5C0A0" size="10.76">
    <point x="127.5" y="76.5" pressure="0.91"/>
    <point x="129.8" y="75.1" pressure="0.91"/>
  </stroke>
  <stroke id="836" atlas="0" sx="1394" sy="57" w="16" h="18" x="109" y="115" layer="0" colour="#0D0A07" size="10.76">
    <point x="116.5" y="125.5" pressure="0.91"/>
    <point x="116.77" y="122.82" pressure="0.91"/>
  </stroke>
  <stroke id="837" atlas="0" sx="1862" sy="95" w="18" h="17" x="201" y="56" layer="0" colour="#B0A5A0" size="10.76">
    <point x="208.5" y="63.5" pressure="0.91"/>
    <point x="210.76" y="64.96" pressure="0.91"/>
  </stroke>
  <stroke id="838" atlas="0" sx="1411" sy="57" w="16" h="18" x="53" y="8" layer="0" colour="#9C9595" size="10.76">
    <point x="61.5" y="15.5" pressure="0.91"/>
    <point x="60.71" y="18.07" pressure="0.91"/>
  </stroke>
  <stroke id="839" atlas="0" sx="1428" sy="57" w="16" h="18" x="254" y="160" layer="0" colour="#34312D" size="10.76">
    <point x="261.5" y="170.5" pressure="0.91"/>
    <point x="262.08" y="167.87" pressure="0.91"/>
  </stroke>
  <stroke id="840" atlas="0" sx="969" sy="149" w="18" h="16" x="238" y="171" layer="0" colour="#4A3F3C" size="10.76">
    <point x="245.5" y="179.5" pressure="0.91"/>
    <point x="248.14" y="178.97" pressure="0.91"/>
  </stroke>
  <stroke id="841" atlas="0" sx="1881" sy="95" w="18" h="17" x="85" y="165" layer="0" colour="#BA432C" size="10.76">
    <point x="95.5" y="172.5" pressure="0.91"/>
    <point x="93.29" y="174.04" pressure="0.91"/>
  </stroke>
  <stroke id="842" atlas="0" sx="1445" sy="57" w="16" h="18" x="219" y="191" layer="0" colour="#BE9D82" size="10.76">
    <point x="226.5" y="201.5" pressure="0.91"/>
    <point x="226.94" y="198.85" pressure="0.91"/>
  </stroke>
  <stroke id="843" atlas="0" sx="1900" sy="95" w="18" h="17" x="46" y="4" layer="0" colour="#939192" size="10.76">
    <point x="56.5" y="11.5" pressure="0.91"/>
    <point x="54.48" y="13.27" pressure="0.91"/>
  </stroke>
  <stroke id="844" atlas="0" sx="1919" sy="95" w="18" h="17" x="148" y="221" layer="0" colour="#C49A96" size="10.76">
    <point x="155.5" y="230.5" pressure="0.91"/>
    <point x="157.63" y="228.86" pressure="0.91"/>
  </stroke>
  <stroke id="845" atlas="0" sx="1938" sy="95" w="18" h="17" x="147" y="86" layer="0" colour="#C9B190" size="10.76">
    <point x="154.5" y="95.5" pressure="0.91"/>
    <point x="156.9" y="94.29" pressure="0.91"/>
  </stroke>
  <stroke id="846" atlas="0" sx="988" sy="149" w="18" h="16" x="176" y="8" layer="0" colour="#DBCECE" size="10.76">
    <point x="186.5" y="15.5" pressure="0.91"/>
    <point x="183.92" y="16.25" pressure="0.91"/>
  </stroke>
  <stroke id="847" atlas="0" sx="1462" sy="57" w="16" h="18" x="240" y="95" layer="0" colour="#CFCDD1" size="10.76">
    <point x="248.5" y="105.5" pressure="0.91"/>
    <point x="248.47" y="102.81" pressure="0.91"/>
  </stroke>
  <stroke id="848" atlas="0" sx="378" sy="19" w="17" h="18" x="173" y="22" layer="0" colour="#726450" size="10.76">
    <point x="180.5" y="29.5" pressure="0.91"/>
    <point x="182.14" y="31.63" pressure="0.91"/>
  </stroke>
  <stroke id="849" atlas="0" sx="396" sy="19" w="17" h="18" x="21" y="56" layer="0" colour="#554967" size="10.76">
    <point x="30.5" y="63.5" pressure="0.91"/>
    <point x="28.77" y="65.56" pressure="0.91"/>
  </stroke>
  <stroke id="850" atlas="0" sx="1957" sy="95" w="18" h="17" x="251" y="93" layer="0" colour="#000000" size="10.76">
    <point x="261.5" y="102.5" pressure="0.91"/>
    <point x="259.43" y="100.78" pressure="0.91"/>
  </stroke>
  <stroke id="851" atlas="0" sx="1976" sy="95" w="18" h="17" x="269" y="219" layer="0" colour="#F3F0EF" size="10.76">
    <point x="276.5" y="228.5" pressure="0.91"/>
    <point x="278.59" y="226.8" pressure="0.91"/>
  </stroke>
  <stroke id="852" atlas="0" sx="1007" sy="149" w="18" h="16" x="230" y="169" layer="0" colour="#644837" size="10.76">
    <point x="237.5" y="177.5" pressure="0.91"/>
    <point x="240.17" y="177.2" pressure="0.91"/>
  </stroke>
  <stroke id="853" atlas="0" sx="1026" sy="149" w="18" h="16" x="115" y="110" layer="0" colour="#383126" size="10.76">
    <point x="122.5" y="117.5" pressure="0.91"/>
    <point x="125.04" y="118.39" pressure="0.91"/>
  </stroke>
  <stroke id="854" atlas="0" sx="1995" sy="95" w="18" h="17" x="77" y="8" layer="0" colour="#C2B7B3" size="10.76">
    <point x="87.5" y="15.5" pressure="0.91"/>
    <point x="85.24" y="16.96" pressure="0.91"/>
  </stroke>
  <stroke id="855" atlas="0" sx="1045" sy="149" w="18" h="16" x="34" y="219" layer="0" colour="#D43E3E" size="10.76">
    <point x="41.5" y="226.5" pressure="0.91"/>
    <point x="44.06" y="227.32" pressure="0.91"/>
  </stroke>
  <stroke id="856" atlas="0" sx="1479" sy="57" w="16" h="18" x="155" y="26" layer="0" colour="#75753C" size="10.76">
    <point x="162.5" y="36.5" pressure="0.91"/>
    <point x="163.03" y="33.86" pressure="0.91"/>
  </stroke>
  <stroke id="857" atlas="0" sx="1064" sy="149" w="18" h="16" x="65" y="7" layer="0" colour="#C6BCB4" size="10.76">
    <point x="75.5" y="14.5" pressure="0.91"/>
    <point x="72.87" y="15.08" pressure="0.91"/>
  </stroke>
  <stroke id="858" atlas="0" sx="1496" sy="57" w="16" h="18" x="47" y="101" layer="0" colour="#AD9A95" size="10.76">
    <point x="54.5" y="108.5" pressure="0.91"/>
    <point x="55.41" y="111.03" pressure="0.91"/>
  </stroke>
  <stroke id="859" atlas="0" sx="414" sy="19" w="17" h="18" x="283" y="147" layer="0" colour="#8C8780" size="10.76">
    <point x="290.5" y="154.5" pressure="0.91"/>
    <point x="291.88" y="156.81" pressure="0.91"/>
  </stroke>
  <stroke id="860" atlas="0" sx="432" sy="19" w="17" h="18" x="218" y="77" layer="0" colour="#CBBCB8" size="10.76">
    <point x="227.5" y="87.5" pressure="0.91"/>
    <point x="225.89" y="85.35" pressure="0.91"/>
  </stroke>
  <stroke id="861" atlas="0" sx="1513" sy="57" w="16" h="18" x="251" y="84" layer="0" colour="#000000" size="10.76">
    <point x="258.5" y="94.5" pressure="0.91"/>
    <point x="258.53" y="91.81" pressure="0.91"/>
  </stroke>
  <stroke id="862" atlas="0" sx="1083" sy="149" w="18" h="16" x="88" y="83" layer="0" colour="#A49FA0" size="10.76">
    <point x="95.5" y="90.5" pressure="0.91"/>
    <point x="98.19" y="90.55" pressure="0.91"/>
  </stroke>
  <stroke id="863" atlas="0" sx="1102" sy="149" w="18" h="16" x="193" y="105" layer="0" colour="#FDF1F0" size="10.76">
    <point x="203.5" y="113.5" pressure="0.91"/>
    <point x="200.83" y="113.21" pressure="0.91"/>
  </stroke>
  <stroke id="864" atlas="0" sx="2014" sy="95" w="18" h="17" x="150" y="107" layer="0" colour="#2F2A1E" size="10.76">
    <point x="157.5" y="116.5" pressure="0.91"/>
    <point x="159.79" y="115.09" pressure="0.91"/>
  </stroke>
  <stroke id="865" atlas="0" sx="1121" sy="149" w="18" h="16" x="135" y="145" layer="0" colour="#12110E" size="10.76">
    <point x="145.5" y="152.5" pressure="0.91"/>
    <point x="142.85" y="152.95" pressure="0.91"/>
  </stroke>
  <stroke id="866" atlas="0" sx="0" sy="113" w="18" h="17" x="297" y="111" layer="0" colour="#B1A7A1" size="10.76">
    <point x="304.5" y="120.5" pressure="0.91"/>
    <point x="306.95" y="119.39" pressure="0.91"/>
  </stroke>
  <stroke id="867" atlas="0" sx="450" sy="19" w="17" h="18" x="234" y="65" layer="0" colour="#CBC9D0" size="10.76">
    <point x="243.5" y="75.5" pressure="0.91"/>
    <point x="241.81" y="73.41" pressure="0.91"/>
  </stroke>
  <stroke id="868" atlas="0" sx="1428" sy="196" w="18" h="9" x="250" y="231" layer="0" colour="#000000" size="10.76">
    <point x="257.5" y="238.5" pressure="0.91"/>
    <point x="260.18" y="238.73" pressure="0.91"/>
  </stroke>
  <stroke id="869" atlas="0" sx="1140" sy="149" w="18" h="16" x="128" y="171" layer="0" colour="#090405" size="10.76">
    <point x="138.5" y="178.5" pressure="0.91"/>
    <point x="135.95" y="179.36" pressure="0.91"/>
  </stroke>
  <stroke id="870" atlas="0" sx="468" sy="19" w="17" h="18" x="251" y="151" layer="0" colour="#252421" size="10.76">
    <point x="260.5" y="161.5" pressure="0.91"/>
    <point x="258.98" y="159.28" pressure="0.91"/>
  </stroke>
  <stroke id="871" atlas="0" sx="1817" sy="113" w="17" h="17" x="294" y="6" layer="0" colour="#C6B7B6" size="10.76">
    <point x="303.5" y="15.5" pressure="0.91"/>
    <point x="301.52" y="13.68" pressure="0.91"/>
  </stroke>
  <stroke id="872" atlas="0" sx="486" sy="19" w="17" h="18" x="269" y="116" layer="0" colour="#9D9B9A" size="10.76">
    <point x="278.5" y="126.5" pressure="0.91"/>
    <point x="276.82" y="124.4" pressure="0.91"/>
  </stroke>
  <stroke id="873" atlas="0" sx="1530" sy="57" w="16" h="18" x="244" y="54" layer="0" colour="#524E4C" size="10.76">
    <point x="252.5" y="64.5" pressure="0.91"/>
    <point x="252.05" y="61.85" pressure="0.91"/>
  </stroke>
  <stroke id="874" atlas="0" sx="19" sy="113" w="18" h="17" x="218" y="11" layer="0" colour="#F5EAE6" size="10.76">
    <point x="225.5" y="18.5" pressure="0.91"/>
    <point x="227.61" y="20.17" pressure="0.91"/>
  </stroke>
  <stroke id="875" atlas="0" sx="229" sy="166" w="9" h="16" x="0" y="176" layer="0" colour="#A8264B" size="10.76">
    <point x="1.5" y="184.5" pressure="0.91"/>
    <point x="0.0" y="184.04" pressure="0.91"/>
  </stroke>
  <stroke id="876" atlas="0" sx="38" sy="113" w="18" h="17" x="84" y="104" layer="0" colour="#151412" size="10.76">
    <point x="94.5" y="111.5" pressure="0.91"/>
    <point x="92.12" y="112.76" pressure="0.91"/>
  </stroke>
  <stroke id="877" atlas="0" sx="57" sy="113" w="18" h="17" x="256" y="134" layer="0" colour="#64655D" size="10.76">
    <point x="263.5" y="141.5" pressure="0.91"/>
    <point x="265.75" y="142.98" pressure="0.91"/>
  </stroke>
  <stroke id="878" atlas="0" sx="1547" sy="57" w="16" h="18" x="67" y="151" layer="0" colour="#C56E40" size="10.76">
    <point x="75.5" y="161.5" pressure="0.91"/>
    <point x="74.86" y="158.89" pressure="0.91"/>
  </stroke>
  <stroke id="879" atlas="0" sx="1564" sy="57" w="16" h="18" x="73" y="144" layer="0" colour="#D3833A" size="10.76">
    <point x="81.5" y="154.5" pressure="0.91"/>
    <point x="80.86" y="151.89" pressure="0.91"/>
  </stroke>
  <stroke id="880" atlas="0" sx="1581" sy="57" w="16" h="18" x="193" y="166" layer="0" colour="#CC5C40" size="10.76">
    <point x="200.5" y="173.5" pressure="0.91"/>
    <point x="201.24" y="176.08" pressure="0.91"/>
  </stroke>
  <stroke id="881" atlas="0" sx="504" sy="19" w="17" h="18" x="9" y="115" layer="0" colour="#A3928F" size="10.76">
    <point x="18.5" y="122.5" pressure="0.91"/>
    <point x="17.39" y="124.95" pressure="0.91"/>
  </stroke>
  <stroke id="882" atlas="0" sx="522" sy="19" w="17" h="18" x="49" y="162" layer="0" colour="#EFA257" size="10.76">
    <point x="56.5" y="169.5" pressure="0.91"/>
    <point x="58.18" y="171.6" pressure="0.91"/>
  </stroke>
  <stroke id="883" atlas="0" sx="1598" sy="57" w="16" h="18" x="270" y="162" layer="0" colour="#514F49" size="10.76">
    <point x="277.5" y="172.5" pressure="0.91"/>
    <point x="278.02" y="169.86" pressure="0.91"/>
  </stroke>
  <stroke id="884" atlas="0" sx="916" sy="166" w="14" h="15" x="306" y="197" layer="0" colour="#161616" size="10.76">
    <point x="313.5" y="204.5" pressure="0.91"/>
    <point x="316.19" y="204.5" pressure="0.91"/>
  </stroke>
  <stroke id="885" atlas="0" sx="540" sy="19" w="17" h="18" x="222" y="40" layer="0" colour="#C5BFB3" size="10.76">
    <point x="229.5" y="47.5" pressure="0.91"/>
    <point x="230.83" y="49.84" pressure="0.91"/>
  </stroke>
  <stroke id="886" atlas="0" sx="1471" sy="183" w="17" h="11" x="194" y="0" layer="0" colour="#D3C9C7" size="10.76">
    <point x="203.5" y="1.5" pressure="0.91"/>
    <point x="201.63" y="3.43" pressure="0.91"/>
  </stroke>
  <stroke id="887" atlas="0" sx="1615" sy="57" w="16" h="18" x="300" y="75" layer="0" colour="#B9B3B2" size="10.76">
    <point x="308.5" y="85.5" pressure="0.91"/>
    <point x="307.74" y="82.92" pressure="0.91"/>
  </stroke>
  <stroke id="888" atlas="0" sx="664" sy="166" w="18" h="15" x="296" y="213" layer="0" colour="#000000" size="10.76">
    <point x="303.5" y="220.5" pressure="0.91"/>
    <point x="306.19" y="220.5" pressure="0.91"/>
  </stroke>
  <stroke id="889" atlas="0" sx="1632" sy="57" w="16" h="18" x="166" y="59" layer="0" colour="#160D05" size="10.76">
    <point x="174.5" y="66.5" pressure="0.91"/>
    <point x="173.59" y="69.03" pressure="0.91"/>
  </stroke>
  <stroke id="890" atlas="0" sx="76" sy="113" w="18" h="17" x="210" y="89" layer="0" colour="#E8D6D1" size="10.76">
    <point x="217.5" y="98.5" pressure="0.91"/>
    <point x="219.69" y="96.94" pressure="0.91"/>
  </stroke>
  <stroke id="891" atlas="0" sx="1159" sy="149" w="18" h="16" x="120" y="2" layer="0" colour="#CAC1B6" size="10.76">
    <point x="127.5" y="10.5" pressure="0.91"/>
    <point x="130.02" y="9.55" pressure="0.91"/>
  </stroke>
  <stroke id="892" atlas="0" sx="1649" sy="57" w="16" h="18" x="228" y="197" layer="0" colour="#000000" size="10.76">
    <point x="236.5" y="207.5" pressure="0.91"/>
    <point x="235.96" y="204.87" pressure="0.91"/>
  </stroke>
  <stroke id="893" atlas="0" sx="1178" sy="149" w="18" h="16" x="273" y="171" layer="0" colour="#363530" size="10.76">
    <point x="280.5" y="179.5" pressure="0.91"/>
    <point x="283.18" y="179.29" pressure="0.91"/>
  </stroke>
  <stroke id="894" atlas="0" sx="558" sy="19" w="17" h="18" x="37" y="205" layer="0" colour="#FF665B" size="10.76">
    <point x="44.5" y="215.5" pressure="0.91"/>
    <point x="45.88" y="213.19" pressure="0.91"/>
  </stroke>
  <stroke id="895" atlas="0" sx="1197" sy="149" w="18" h="16" x="297" y="176" layer="0" colour="#000000" size="10.76">
    <point x="304.5" y="184.5" pressure="0.91"/>
    <point x="307.16" y="184.08" pressure="0.91"/>
  </stroke>
  <stroke id="896" atlas="0" sx="95" sy="113" w="18" h="17" x="147" y="5" layer="0" colour="#876F61" size="10.76">
    <point x="154.5" y="14.5" pressure="0.91"/>
    <point x="156.68" y="12.92" pressure="0.91"/>
  </stroke>
  <stroke id="897" atlas="0" sx="114" sy="113" w="18" h="17" x="69" y="127" layer="0" colour="#5E4C42" size="10.76">
    <point x="79.5" y="134.5" pressure="0.91"/>
    <point x="77.06" y="135.63" pressure="0.91"/>
  </stroke>
  <stroke id="898" atlas="0" sx="133" sy="113" w="18" h="17" x="192" y="60" layer="0" colour="#EAE0D3" size="10.76">
    <point x="202.5" y="67.5" pressure="0.91"/>
    <point x="200.12" y="68.75" pressure="0.91"/>
  </stroke>
  <stroke id="899" atlas="0" sx="1216" sy="149" w="18" h="16" x="41" y="185" layer="0" colour="#D07043" size="10.76">
    <point x="48.5" y="193.5" pressure="0.91"/>
    <point x="51.17" y="193.19" pressure="0.91"/>
  </stroke>
  <stroke id="900" atlas="0" sx="152" sy="113" w="18" h="17" x="189" y="192" layer="0" colour="#C36F33" size="10.76">
    <point x="196.5" y="201.5" pressure="0.91"/>
    <point x="198.61" y="199.83" pressure="0.91"/>
  </stroke>
  <stroke id="901" atlas="0" sx="1666" sy="57" w="16" h="18" x="38" y="68" layer="0" colour="#B7B1A5" size="10.76">
    <point x="46.5" y="75.5" pressure="0.91"/>
    <point x="46.29" y="78.18" pressure="0.91"/>
  </stroke>
  <stroke id="902" atlas="0" sx="576" sy="19" w="17" h="18" x="219" y="105" layer="0" colour="#B5ABA4" size="10.76">
    <point x="228.5" y="112.5" pressure="0.91"/>
    <point x="226.88" y="114.65" pressure="0.91"/>
  </stroke>
  <stroke id="903" atlas="0" sx="1683" sy="57" w="16" h="18" x="200" y="172" layer="0" colour="#D6772F" size="10.76">
    <point x="208.5" y="182.5" pressure="0.91"/>
    <point x="208.35" y="179.81" pressure="0.91"/>
  </stroke>
  <stroke id="904" atlas="0" sx="796" sy="166" w="17" h="15" x="296" y="0" layer="0" colour="#928682" size="10.76">
    <point x="305.5" y="7.5" pressure="0.91"/>
    <point x="303.55" y="5.64" pressure="0.91"/>
  </stroke>
  <stroke id="905" atlas="0" sx="1235" sy="149" w="18" h="16" x="89" y="133" layer="0" colour="#817A78" size="10.76">
    <point x="96.5" y="140.5" pressure="0.91"/>
    <point x="99.02" y="141.45" pressure="0.91"/>
  </stroke>
  <stroke id="906" atlas="0" sx="1043" sy="76" w="14" h="18" x="0" y="159" layer="0" colour="#A22714" size="10.76">
    <point x="6.5" y="166.5" pressure="0.91"/>
    <point x="5.37" y="168.94" pressure="0.91"/>
  </stroke>
  <stroke id="907" atlas="0" sx="1221" sy="76" w="8" h="18" x="312" y="145" layer="0" colour="#706965" size="10.76">
    <point x="319.5" y="155.5" pressure="0.91"/>
    <point x="319.99" y="153.27" pressure="0.91"/>
  </stroke>
  <stroke id="908" atlas="0" sx="594" sy="19" w="17" h="18" x="136" y="58" layer="0" colour="#CEA58F" size="10.76">
    <point x="145.5" y="68.5" pressure="0.91"/>
    <point x="144.35" y="66.07" pressure="0.91"/>
  </stroke>
  <stroke id="909" atlas="0" sx="1835" sy="113" w="17" h="17" x="48" y="201" layer="0" colour="#C98039" size="10.76">
    <point x="57.5" y="210.5" pressure="0.91"/>
    <point x="55.6" y="208.59" pressure="0.91"/>
  </stroke>
  <stroke id="910" atlas="0" sx="1254" sy="149" w="18" h="16" x="165" y="132" layer="0" colour="#352F2B" size="10.76">
    <point x="175.5" y="140.5" pressure="0.91"/>
    <point x="172.82" y="140.23" pressure="0.91"/>
  </stroke>
  <stroke id="911" atlas="0" sx="612" sy="19" w="17" h="18" x="67" y="135" layer="0" colour="#BA5B38" size="10.76">
    <point x="76.5" y="145.5" pressure="0.91"/>
    <point x="75.14" y="143.18" pressure="0.91"/>
  </stroke>
  <stroke id="912" atlas="0" sx="171" sy="113" w="18" h="17" x="47" y="192" layer="0" colour="#CA5130" size="10.76">
    <point x="54.5" y="199.5" pressure="0.91"/>
    <point x="56.91" y="200.69" pressure="0.91"/>
  </stroke>
  <stroke id="913" atlas="0" sx="190" sy="113" w="18" h="17" x="164" y="178" layer="0" colour="#B25419" size="10.76">
    <point x="174.5" y="185.5" pressure="0.91"/>
    <point x="172.14" y="186.79" pressure="0.91"/>
  </stroke>
  <stroke id="914" atlas="0" sx="630" sy="19" w="17" h="18" x="213" y="160" layer="0" colour="#D3C7C2" size="10.76">
    <point x="220.5" y="167.5" pressure="0.91"/>
    <point x="222.19" y="169.59" pressure="0.91"/>
  </stroke>
  <stroke id="915" atlas="0" sx="209" sy="113" w="18" h="17" x="171" y="75" layer="0" colour="#CCC2BE" size="10.76">
    <point x="181.5" y="82.5" pressure="0.91"/>
    <point x="179.16" y="83.82" pressure="0.91"/>
  </stroke>
  <stroke id="916" atlas="0" sx="1853" sy="113" w="17" h="17" x="130" y="190" layer="0" colour="#B45128" size="10.76">
    <point x="137.5" y="197.5" pressure="0.91"/>
    <point x="139.39" y="199.42" pressure="0.91"/>
  </stroke>
  <stroke id="917" atlas="0" sx="648" sy="19" w="17" h="18" x="43" y="30" layer="0" colour="#AD9D98" size="10.76">
    <point x="52.5" y="40.5" pressure="0.91"/>
    <point x="51.4" y="38.05" pressure="0.91"/>
  </stroke>
  <stroke id="918" atlas="0" sx="1871" sy="113" w="17" h="17" x="215" y="101" layer="0" colour="#C1BBB1" size="10.76">
    <point x="222.5" y="110.5" pressure="0.91"/>
    <point x="224.41" y="108.61" pressure="0.91"/>
  </stroke>
  <stroke id="919" atlas="0" sx="683" sy="166" w="18" h="15" x="225" y="0" layer="0" colour="#DDD5CD" size="10.76">
    <point x="235.5" y="7.5" pressure="0.91"/>
    <point x="232.96" y="6.62" pressure="0.91"/>
  </stroke>
  <stroke id="920" atlas="0" sx="666" sy="19" w="17" h="18" x="220" y="85" layer="0" colour="#C1B1AD" size="10.76">
    <point x="227.5" y="95.5" pressure="0.91"/>
    <point x="229.07" y="93.31" pressure="0.91"/>
  </stroke>
  <stroke id="921" atlas="0" sx="1700" sy="57" w="16" h="18" x="270" y="16" layer="0" colour="#C3B8B7" size="10.76">
    <point x="278.5" y="23.5" pressure="0.91"/>
    <point x="278.08" y="26.16" pressure="0.91"/>
  </stroke>
  <stroke id="922" atlas="0" sx="228" sy="113" w="18" h="17" x="152" y="185" layer="0" colour="#BD342A" size="10.76">
    <point x="162.5" y="192.5" pressure="0.91"/>
    <point x="160.07" y="193.65" pressure="0.91"/>
  </stroke>
  <stroke id="923" atlas="0" sx="1717" sy="57" w="16" h="18" x="289" y="82" layer="0" colour="#D4CFC8" size="10.76">
    <point x="297.5" y="92.5" pressure="0.91"/>
    <point x="296.68" y="89.94" pressure="0.91"/>
  </stroke>
  <stroke id="924" atlas="0" sx="247" sy="113" w="18" h="17" x="97" y="20" layer="0" colour="#B8A698" size="10.76">
    <point x="104.5" y="29.5" pressure="0.91"/>
    <point x="106.7" y="27.95" pressure="0.91"/>
  </stroke>
  <stroke id="925" atlas="0" sx="266" sy="113" w="18" h="17" x="46" y="170" layer="0" colour="#FF905B" size="10.76">
    <point x="56.5" y="177.5" pressure="0.91"/>
    <point x="54.14" y="178.79" pressure="0.91"/>
  </stroke>
  <stroke id="926" atlas="0" sx="101" sy="131" w="13" h="17" x="0" y="0" layer="0" colour="#A7A1AE" size="10.76">
    <point x="2.5" y="9.5" pressure="0.91"/>
    <point x="4.57" y="7.78" pressure="0.91"/>
  </stroke>
  <stroke id="927" atlas="0" sx="1273" sy="149" w="18" h="16" x="98" y="85" layer="0" colour="#AEA4AB" size="10.76">
    <point x="105.5" y="93.5" pressure="0.91"/>
    <point x="108.16" y="93.13" pressure="0.91"/>
  </stroke>
  <stroke id="928" atlas="0" sx="684" sy="19" w="17" h="18" x="137" y="84" layer="0" colour="#B6837C" size="10.76">
    <point x="146.5" y="94.5" pressure="0.91"/>
    <point x="144.95" y="92.3" pressure="0.91"/>
  </stroke>
  <stroke id="929" atlas="0" sx="1889" sy="113" w="17" h="17" x="107" y="9" layer="0" colour="#BEB0AD" size="10.76">
    <point x="114.5" y="18.5" pressure="0.91"/>
    <point x="116.28" y="16.49" pressure="0.91"/>
  </stroke>
  <stroke id="930" atlas="0" sx="86" sy="131" w="14" h="17" x="0" y="8" layer="0" colour="#3E2D72" size="10.76">
    <point x="3.5" y="17.5" pressure="0.91"/>
    <point x="5.72" y="15.99" pressure="0.91"/>
  </stroke>
  <stroke id="931" atlas="0" sx="1734" sy="57" w="16" h="18" x="45" y="66" layer="0" colour="#ABA59C" size="10.76">
    <point x="53.5" y="73.5" pressure="0.91"/>
    <point x="53.45" y="76.19" pressure="0.91"/>
  </stroke>
  <stroke id="932" atlas="0" sx="285" sy="113" w="18" h="17" x="201" y="153" layer="0" colour="#F9B29F" size="10.76">
    <point x="208.5" y="160.5" pressure="0.91"/>
    <point x="210.7" y="162.04" pressure="0.91"/>
  </stroke>
  <stroke id="933" atlas="0" sx="1751" sy="57" w="16" h="18" x="23" y="46" layer="0" colour="#15051E" size="10.76">
    <point x="31.5" y="53.5" pressure="0.91"/>
    <point x="31.3" y="56.18" pressure="0.91"/>
  </stroke>
  <stroke id="934" atlas="0" sx="1768" sy="57" w="16" h="18" x="4" y="20" layer="0" colour="#29113F" size="10.76">
    <point x="12.5" y="30.5" pressure="0.91"/>
    <point x="11.92" y="27.87" pressure="0.91"/>
  </stroke>
  <stroke id="935" atlas="0" sx="1785" sy="57" w="16" h="18" x="129" y="71" layer="0" colour="#DFB19E" size="10.76">
    <point x="136.5" y="81.5" pressure="0.91"/>
    <point x="137.35" y="78.95" pressure="0.91"/>
  </stroke>
  <stroke id="936" atlas="0" sx="1292" sy="149" w="18" h="16" x="90" y="9" layer="0" colour="#C2BBB5" size="10.76">
    <point x="100.5" y="17.5" pressure="0.91"/>
    <point x="97.81" y="17.41" pressure="0.91"/>
  </stroke>
  <stroke id="937" atlas="0" sx="702" sy="19" w="17" h="18" x="42" y="44" layer="0" colour="#D3C2BD" size="10.76">
    <point x="49.5" y="54.5" pressure="0.91"/>
    <point x="51.18" y="52.4" pressure="0.91"/>
  </stroke>
  <stroke id="938" atlas="0" sx="1311" sy="149" w="18" h="16" x="123" y="200" layer="0" colour="#D84636" size="10.76">
    <point x="133.5" y="208.5" pressure="0.91"/>
    <point x="130.98" y="207.55" pressure="0.91"/>
  </stroke>
  <stroke id="939" atlas="0" sx="204" sy="131" w="11" h="17" x="0" y="140" layer="0" colour="#761020" size="10.76">
    <point x="0.5" y="147.5" pressure="0.91"/>
    <point x="2.57" y="149.21" pressure="0.91"/>
  </stroke>
  <stroke id="940" atlas="0" sx="1802" sy="57" w="16" h="18" x="33" y="100" layer="0" colour="#8F2310" size="10.76">
    <point x="40.5" y="107.5" pressure="0.91"/>
    <point x="40.61" y="110.19" pressure="0.91"/>
  </stroke>
  <stroke id="941" atlas="0" sx="720" sy="19" w="17" h="18" x="5" y="86" layer="0" colour="#9F3C34" size="10.76">
    <point x="14.5" y="96.5" pressure="0.91"/>
    <point x="12.92" y="94.32" pressure="0.91"/>
  </stroke>
  <stroke id="942" atlas="0" sx="304" sy="113" w="18" h="17" x="72" y="73" layer="0" colour="#B7ADAC" size="10.76">
    <point x="82.5" y="80.5" pressure="0.91"/>
    <point x="80.06" y="81.64" pressure="0.91"/>
  </stroke>
  <stroke id="943" atlas="0" sx="323" sy="113" w="18" h="17" x="275" y="214" layer="0" colour="#282726" size="10.76">
    <point x="285.5" y="223.5" pressure="0.91"/>
    <point x="283.31" y="221.94" pressure="0.91"/>
  </stroke>
  <stroke id="944" atlas="0" sx="1819" sy="57" w="16" h="18" x="220" y="161" layer="0" colour="#BAB2A5" size="10.76">
    <point x="228.5" y="171.5" pressure="0.91"/>
    <point x="228.47" y="168.81" pressure="0.91"/>
  </stroke>
  <stroke id="945" atlas="0" sx="1836" sy="57" w="16" h="18" x="66" y="206" layer="0" colour="#D06129" size="10.76">
    <point x="73.5" y="216.5" pressure="0.91"/>
    <point x="73.86" y="213.83" pressure="0.91"/>
  </stroke>
  <stroke id="946" atlas="0" sx="1853" sy="57" w="16" h="18" x="191" y="152" layer="0" colour="#F08458" size="10.76">
    <point x="198.5" y="159.5" pressure="0.91"/>
    <point x="199.17" y="162.1" pressure="0.91"/>
  </stroke>
  <stroke id="947" atlas="0" sx="1104" sy="166" w="16" h="14" x="296" y="226" layer="0" colour="#101010" size="10.76">
    <point x="304.5" y="236.5" pressure="0.91"/>
    <point x="303.88" y="233.88" pressure="0.91"/>
  </stroke>
  <stroke id="948" atlas="0" sx="1870" sy="57" w="16" h="18" x="5" y="168" layer="0" colour="#6A0C21" size="10.76">
    <point x="12.5" y="178.5" pressure="0.91"/>
    <point x="12.62" y="175.81" pressure="0.91"/>
  </stroke>
  <stroke id="949" atlas="0" sx="1330" sy="149" w="18" h="16" x="70" y="170" layer="0" colour="#E29642" size="10.76">
    <point x="77.5" y="178.5" pressure="0.91"/>
    <point x="80.15" y="178.04" pressure="0.91"/>
  </stroke>
  <stroke id="950" atlas="0" sx="738" sy="19" w="17" h="18" x="284" y="208" layer="0" colour="#262626" size="10.76">
    <point x="293.5" y="218.5" pressure="0.91"/>
    <point x="291.72" y="216.48" pressure="0.91"/>
  </stroke>
  <stroke id="951" atlas="0" sx="702" sy="166" w="18" h="15" x="292" y="208" layer="0" colour="#000000" size="10.76">
    <point x="299.5" y="215.5" pressure="0.91"/>
    <point x="302.19" y="215.5" pressure="0.91"/>
  </stroke>
  <stroke id="952" atlas="0" sx="756" sy="19" w="17" h="18" x="87" y="192" layer="0" colour="#E98B51" size="10.76">
    <point x="96.5" y="202.5" pressure="0.91"/>
    <point x="95.07" y="200.22" pressure="0.91"/>
  </stroke>
  <stroke id="953" atlas="0" sx="1907" sy="113" w="17" h="17" x="237" y="144" layer="0" colour="#3D3B3A" size="10.76">
    <point x="244.5" y="153.5" pressure="0.91"/>
    <point x="246.4" y="151.6" pressure="0.91"/>
  </stroke>
  <stroke id="954" atlas="0" sx="1887" sy="57" w="16" h="18" x="260" y="159" layer="0" colour="#423F3D" size="10.76">
    <point x="267.5" y="166.5" pressure="0.91"/>
    <point x="268.2" y="169.1" pressure="0.91"/>
  </stroke>
  <stroke id="955" atlas="0" sx="342" sy="113" w="18" h="17" x="243" y="220" layer="0" colour="#6E6A63" size="10.76">
    <point x="250.5" y="229.5" pressure="0.91"/>
    <point x="252.63" y="227.85" pressure="0.91"/>
  </stroke>
  <stroke id="956" atlas="0" sx="1904" sy="57" w="16" h="18" x="125" y="128" layer="0" colour="#000000" size="10.76">
    <point x="133.5" y="138.5" pressure="0.91"/>
    <point x="133.17" y="135.83" pressure="0.91"/>
  </stroke>
  <stroke id="957" atlas="0" sx="1921" sy="57" w="16" h="18" x="18" y="177" layer="0" colour="#A0303D" size="10.76">
    <point x="26.5" y="184.5" pressure="0.91"/>
    <point x="25.89" y="187.12" pressure="0.91"/>
  </stroke>
  <stroke id="958" atlas="0" sx="1938" sy="57" w="16" h="18" x="200" y="86" layer="0" colour="#BAACAA" size="10.76">
    <point x="207.5" y="93.5" pressure="0.91"/>
    <point x="207.82" y="96.17" pressure="0.91"/>
  </stroke>
  <stroke id="959" atlas="0" sx="774" sy="19" w="17" h="18" x="211" y="194" layer="0" colour="#E4663A" size="10.76">
    <point x="218.5" y="201.5" pressure="0.91"/>
    <point x="219.64" y="203.93" pressure="0.91"/>
  </stroke>
  <stroke id="960" atlas="0" sx="361" sy="113" w="18" h="17" x="196" y="6" layer="0" colour="#B3ACA4" size="10.76">
    <point x="206.5" y="13.5" pressure="0.91"/>
    <point x="204.23" y="14.95" pressure="0.91"/>
  </stroke>
  <stroke id="961" atlas="0" sx="792" sy="19" w="17" h="18" x="16" y="124" layer="0" colour="#918180" size="10.76">
    <point x="25.5" y="134.5" pressure="0.91"/>
    <point x="24.28" y="132.1" pressure="0.91"/>
  </stroke>
  <stroke id="962" atlas="0" sx="216" sy="131" w="11" h="17" x="309" y="78" layer="0" colour="#C9C3C1" size="10.76">
    <point x="318.5" y="87.5" pressure="0.91"/>
    <point x="316.53" y="85.67" pressure="0.91"/>
  </stroke>
  <stroke id="963" atlas="0" sx="1349" sy="149" w="18" h="16" x="119" y="205" layer="0" colour="#BA4C39" size="10.76">
    <point x="129.5" y="213.5" pressure="0.91"/>
    <point x="126.88" y="212.88" pressure="0.91"/>
  </stroke>
  <stroke id="964" atlas="0" sx="1955" sy="57" w="16" h="18" x="204" y="21" layer="0" colour="#CCC1BB" size="10.76">
    <point x="212.5" y="31.5" pressure="0.91"/>
    <point x="212.1" y="28.84" pressure="0.91"/>
  </stroke>
  <stroke id="965" atlas="0" sx="1925" sy="113" w="17" h="17" x="90" y="187" layer="0" colour="#CE6C3D" size="10.76">
    <point x="99.5" y="196.5" pressure="0.91"/>
    <point x="97.57" y="194.63" pressure="0.91"/>
  </stroke>
  <stroke id="966" atlas="0" sx="1972" sy="57" w="16" h="18" x="74" y="132" layer="0" colour="#8C7260" size="10.76">
    <point x="82.5" y="142.5" pressure="0.91"/>
    <point x="81.49" y="140.01" pressure="0.91"/>
  </stroke>
  <stroke id="967" atlas="0" sx="1989" sy="57" w="16" h="18" x="248" y="111" layer="0" colour="#ABA6A3" size="10.76">
    <point x="256.5" y="118.5" pressure="0.91"/>
    <point x="256.15" y="121.17" pressure="0.91"/>
  </stroke>
  <stroke id="968" atlas="0" sx="380" sy="113" w="18" h="17" x="277" y="8" layer="0" colour="#CEBFBE" size="10.76">
    <point x="287.5" y="17.5" pressure="0.91"/>
    <point x="285.08" y="16.33" pressure="0.91"/>
  </stroke>
  <stroke id="969" atlas="0" sx="2006" sy="57" w="16" h="18" x="156" y="212" layer="0" colour="#D9D2C5" size="10.76">
    <point x="164.5" y="222.5" pressure="0.91"/>
    <point x="163.78" y="219.91" pressure="0.91"/>
  </stroke>
  <stroke id="970" atlas="0" sx="1462" sy="166" w="16" h="12" x="20" y="228" layer="0" colour="#FF8B76" size="10.76">
    <point x="27.5" y="238.5" pressure="0.91"/>
    <point x="27.55" y="235.81" pressure="0.91"/>
  </stroke>
  <stroke id="971" atlas="0" sx="1154" sy="76" w="12" h="18" x="0" y="109" layer="0" colour="#D8CED3" size="10.76">
    <point x="3.5" y="119.5" pressure="0.91"/>
    <point x="3.9" y="116.84" pressure="0.91"/>
  </stroke>
  <stroke id="972" atlas="0" sx="1489" sy="183" w="17" h="11" x="134" y="0" layer="0" colour="#C5BDBB" size="10.76">
    <point x="143.5" y="0.5" pressure="0.91"/>
    <point x="142.4" y="2.95" pressure="0.91"/>
  </stroke>
  <stroke id="973" atlas="0" sx="810" sy="19" w="17" h="18" x="32" y="222" layer="0" colour="#F5944A" size="10.76">
    <point x="41.5" y="232.5" pressure="0.91"/>
    <point x="40.11" y="230.19" pressure="0.91"/>
  </stroke>
  <stroke id="974" atlas="0" sx="1368" sy="149" w="18" h="16" x="94" y="89" layer="0" colour="#2F2C30" size="10.76">
    <point x="101.5" y="97.5" pressure="0.91"/>
    <point x="104.11" y="96.86" pressure="0.91"/>
  </stroke>
  <stroke id="975" atlas="0" sx="2023" sy="57" w="16" h="18" x="31" y="114" layer="0" colour="#500817" size="10.76">
    <point x="38.5" y="121.5" pressure="0.91"/>
    <point x="38.74" y="124.18" pressure="0.91"/>
  </stroke>
  <stroke id="976" atlas="0" sx="828" sy="19" w="17" h="18" x="150" y="134" layer="0" colour="#0B0B0B" size="10.76">
    <point x="159.5" y="141.5" pressure="0.91"/>
    <point x="157.94" y="143.69" pressure="0.91"/>
  </stroke>
  <stroke id="977" atlas="0" sx="0" sy="76" w="16" h="18" x="243" y="132" layer="0" colour="#B6B3B4" size="10.76">
    <point x="250.5" y="142.5" pressure="0.91"/>
    <point x="250.83" y="139.83" pressure="0.91"/>
  </stroke>
  <stroke id="978" atlas="0" sx="846" sy="19" w="17" h="18" x="115" y="119" layer="0" colour="#25190F" size="10.76">
    <point x="122.5" y="126.5" pressure="0.91"/>
    <point x="123.98" y="128.75" pressure="0.91"/>
  </stroke>
  <stroke id="979" atlas="0" sx="874" sy="76" w="15" h="18" x="62" y="123" layer="0" colour="#985B49" size="10.76">
    <point x="69.5" y="133.5" pressure="0.91"/>
    <point x="69.49" y="130.81" pressure="0.91"/>
  </stroke>
  <stroke id="980" atlas="0" sx="399" sy="113" w="18" h="17" x="97" y="138" layer="0" colour="#716A68" size="10.76">
    <point x="104.5" y="147.5" pressure="0.91"/>
    <point x="106.9" y="146.29" pressure="0.91"/>
  </stroke>
  <stroke id="981" atlas="0" sx="1387" sy="149" w="18" h="16" x="32" y="182" layer="0" colour="#FE9E52" size="10.76">
    <point x="42.5" y="190.5" pressure="0.91"/>
    <point x="39.84" y="190.07" pressure="0.91"/>
  </stroke>
  <stroke id="982" atlas="0" sx="1190" sy="76" w="10" h="18" x="0" y="210" layer="0" colour="#C9BDC3" size="10.76">
    <point x="1.5" y="220.5" pressure="0.91"/>
    <point x="1.58" y="217.81" pressure="0.91"/>
  </stroke>
  <stroke id="983" atlas="0" sx="1121" sy="166" w="18" h="13" x="127" y="0" layer="0" colour="#A9A19E" size="10.76">
    <point x="134.5" y="5.5" pressure="0.91"/>
    <point x="137.02" y="4.55" pressure="0.91"/>
  </stroke>
  <stroke id="984" atlas="0" sx="1228" sy="166" w="16" h="13" x="244" y="0" layer="0" colour="#9A7C63" size="10.76">
    <point x="251.5" y="5.5" pressure="0.91"/>
    <point x="252.25" y="2.92" pressure="0.91"/>
  </stroke>
  <stroke id="985" atlas="0" sx="17" sy="76" w="16" h="18" x="11" y="131" layer="0" colour="#B0A69A" size="10.76">
    <point x="18.5" y="138.5" pressure="0.91"/>
    <point x="18.6" y="141.19" pressure="0.91"/>
  </stroke>
  <stroke id="986" atlas="0" sx="34" sy="76" w="16" h="18" x="231" y="87" layer="0" colour="#E9E3E6" size="10.76">
    <point x="238.5" y="94.5" pressure="0.91"/>
    <point x="238.53" y="97.19" pressure="0.91"/>
  </stroke>
  <stroke id="987" atlas="0" sx="418" sy="113" w="18" h="17" x="160" y="174" layer="0" colour="#43100C" size="10.76">
    <point x="170.5" y="181.5" pressure="0.91"/>
    <point x="168.26" y="182.99" pressure="0.91"/>
  </stroke>
  <stroke id="988" atlas="0" sx="437" sy="113" w="18" h="17" x="165" y="51" layer="0" colour="#462F0F" size="10.76">
    <point x="172.5" y="58.5" pressure="0.91"/>
    <point x="174.69" y="60.06" pressure="0.91"/>
  </stroke>
  <stroke id="989" atlas="0" sx="1406" sy="149" w="18" h="16" x="56" y="187" layer="0" colour="#FFA463" size="10.76">
    <point x="63.5" y="194.5" pressure="0.91"/>
    <point x="66.18" y="194.73" pressure="0.91"/>
  </stroke>
  <stroke id="990" atlas="0" sx="1152" sy="196" w="8" h="11" x="312" y="229" layer="0" colour="#181818" size="10.76">
    <point x="319.5" y="236.5" pressure="0.91"/>
    <point x="319.99" y="236.5" pressure="0.91"/>
  </stroke>
  <stroke id="991" atlas="0" sx="864" sy="19" w="17" h="18" x="69" y="201" layer="0" colour="#B32D29" size="10.76">
    <point x="76.5" y="211.5" pressure="0.91"/>
    <point x="78.21" y="209.42" pressure="0.91"/>
  </stroke>
  <stroke id="992" atlas="0" sx="51" sy="76" w="16" h="18" x="185" y="42" layer="0" colour="#E0D9D0" size="10.76">
    <point x="192.5" y="49.5" pressure="0.91"/>
    <point x="193.12" y="52.12" pressure="0.91"/>
  </stroke>
  <stroke id="993" atlas="0" sx="882" sy="19" w="17" h="18" x="99" y="101" layer="0" colour="#000000" size="10.76">
    <point x="106.5" y="111.5" pressure="0.91"/>
    <point x="107.78" y="109.13" pressure="0.91"/>
  </stroke>
  <stroke id="994" atlas="0" sx="1425" sy="149" w="18" h="16" x="34" y="139" layer="0" colour="#CD7765" size="10.76">
    <point x="44.5" y="147.5" pressure="0.91"/>
    <point x="41.99" y="146.54" pressure="0.91"/>
  </stroke>
  <stroke id="995" atlas="0" sx="900" sy="19" w="17" h="18" x="13" y="61" layer="0" colour="#2B1641" size="10.76">
    <point x="22.5" y="68.5" pressure="0.91"/>
    <point x="21.31" y="70.91" pressure="0.91"/>
  </stroke>
  <stroke id="996" atlas="0" sx="456" sy="113" w="18" h="17" x="168" y="106" layer="0" colour="#B9B1AF" size="10.76">
    <point x="175.5" y="113.5" pressure="0.91"/>
    <point x="177.72" y="115.02" pressure="0.91"/>
  </stroke>
  <stroke id="997" atlas="0" sx="918" sy="19" w="17" h="18" x="286" y="96" layer="0" colour="#DED9CC" size="10.76">
    <point x="293.5" y="106.5" pressure="0.91"/>
    <point x="294.56" y="104.03" pressure="0.91"/>
  </stroke>
  <stroke id="998" atlas="0" sx="68" sy="76" w="16" h="18" x="49" y="108" layer="0" colour="#A18F8A" size="10.76">
    <point x="56.5" y="115.5" pressure="0.91"/>
    <point x="57.13" y="118.11" pressure="0.91"/>
  </stroke>
  <stroke id="999" atlas="0" sx="475" sy="113" w="18" h="17" x="206" y="148" layer="0" colour="#D9D6DA" size="10.76">
    <point x="213.5" y="155.5" pressure="0.91"/>
    <point x="215.56" y="157.23" pressure="0.91"/>
  </stroke>
  <stroke id="1000" atlas="0" sx="1444" sy="149" w="18" h="16" x="190" y="118" layer="0" colour="#F6EFEC" size="10.76">
    <point x="197.5" y="125.5" pressure="0.91"/>
    <point x="200.03" y="126.4" pressure="0.91"/>
  </stroke>
  <stroke id="1001" atlas="0" sx="1610" sy="196" w="16" h="8" x="184" y="0" layer="0" colour="#F0E5E3" size="10.76">
    <point x="191.5" y="0.5" pressure="0.91"/>
    <point x="192.4" y="0.0" pressure="0.91"/>
  </stroke>
  <stroke id="1002" atlas="0" sx="85" sy="76" w="16" h="18" x="187" y="9" layer="0" colour="#A59C9A" size="10.76">
    <point x="194.5" y="16.5" pressure="0.91"/>
    <point x="194.7" y="19.18" pressure="0.91"/>
  </stroke>
  <stroke id="1003" atlas="0" sx="102" sy="76" w="16" h="18" x="202" y="28" layer="0" colour="#E1D5CF" size="10.76">
    <point x="209.5" y="38.5" pressure="0.91"/>
    <point x="209.56" y="35.81" pressure="0.91"/>
  </stroke>
  <stroke id="1004" atlas="0" sx="1463" sy="149" w="18" h="16" x="165" y="164" layer="0" colour="#241411" size="10.76">
    <point x="172.5" y="172.5" pressure="0.91"/>
    <point x="175.05" y="171.64" pressure="0.91"/>
  </stroke>
  <stroke id="1005" atlas="0" sx="890" sy="76" w="15" h="18" x="245" y="83" layer="0" colour="#7F7E7B" size="10.76">
    <point x="252.5" y="93.5" pressure="0.91"/>
    <point x="252.51" y="90.81" pressure="0.91"/>
  </stroke>
  <stroke id="1006" atlas="0" sx="1482" sy="149" w="18" h="16" x="264" y="122" layer="0" colour="#C3C0C8" size="10.76">
    <point x="271.5" y="130.5" pressure="0.91"/>
    <point x="274.19" y="130.37" pressure="0.91"/>
  </stroke>
  <stroke id="1007" atlas="0" sx="119" sy="76" w="16" h="18" x="19" y="216" layer="0" colour="#E7927A" size="10.76">
    <point x="27.5" y="226.5" pressure="0.91"/>
    <point x="27.19" y="223.83" pressure="0.91"/>
  </stroke>
  <stroke id="1008" atlas="0" sx="721" sy="166" w="18" h="15" x="265" y="186" layer="0" colour="#000000" size="10.76">
    <point x="272.5" y="193.5" pressure="0.91"/>
    <point x="275.19" y="193.5" pressure="0.91"/>
  </stroke>
  <stroke id="1009" atlas="0" sx="1035" sy="166" w="17" h="14" x="46" y="0" layer="0" colour="#B0AEAF" size="10.76">
    <point x="55.5" y="3.5" pressure="0.91"/>
    <point x="53.93" y="5.69" pressure="0.91"/>
  </stroke>
  <stroke id="1010" atlas="0" sx="494" sy="113" w="18" h="17" x="281" y="20" layer="0" colour="#A69D9D" size="10.76">
    <point x="291.5" y="27.5" pressure="0.91"/>
    <point x="289.42" y="29.21" pressure="0.91"/>
  </stroke>
  <stroke id="1011" atlas="0" sx="936" sy="19" w="17" h="18" x="16" y="149" layer="0" colour="#93877F" size="10.76">
    <point x="23.5" y="156.5" pressure="0.91"/>
    <point x="24.9" y="158.8" pressure="0.91"/>
  </stroke>
  <stroke id="1012" atlas="0" sx="1501" sy="149" w="18" h="16" x="171" y="44" layer="0" colour="#2E1F0C" size="10.76">
    <point x="178.5" y="51.5" pressure="0.91"/>
    <point x="181.02" y="52.44" pressure="0.91"/>
  </stroke>
  <stroke id="1013" atlas="0" sx="1520" sy="149" w="18" h="16" x="53" y="61" layer="0" colour="#BCB3AC" size="10.76">
    <point x="60.5" y="69.5" pressure="0.91"/>
    <point x="63.18" y="69.23" pressure="0.91"/>
  </stroke>
  <stroke id="1014" atlas="0" sx="954" sy="19" w="17" h="18" x="137" y="27" layer="0" colour="#837652" size="10.76">
    <point x="146.5" y="37.5" pressure="0.91"/>
    <point x="145.44" y="35.03" pressure="0.91"/>
  </stroke>
  <stroke id="1015" atlas="0" sx="1943" sy="113" w="17" h="17" x="271" y="152" layer="0" colour="#5C5852" size="10.76">
    <point x="278.5" y="161.5" pressure="0.91"/>
    <point x="280.5" y="159.7" pressure="0.91"/>
  </stroke>
  <stroke id="1016" atlas="0" sx="513" sy="113" w="18" h="17" x="191" y="144" layer="0" colour="#F9A5A5" size="10.76">
    <point x="198.5" y="151.5" pressure="0.91"/>
    <point x="200.72" y="153.02" pressure="0.91"/>
  </stroke>
  <stroke id="1017" atlas="0" sx="532" sy="113" w="18" h="17" x="176" y="151" layer="0" colour="#47393B" size="10.76">
    <point x="183.5" y="160.5" pressure="0.91"/>
    <point x="185.97" y="159.42" pressure="0.91"/>
  </stroke>
  <stroke id="1018" atlas="0" sx="972" sy="19" w="17" h="18" x="191" y="175" layer="0" colour="#FF8B4E" size="10.76">
    <point x="200.5" y="182.5" pressure="0.91"/>
    <point x="198.76" y="184.55" pressure="0.91"/>
  </stroke>
  <stroke id="1019" atlas="0" sx="1114" sy="76" w="13" h="18" x="0" y="169" layer="0" colour="#891215" size="10.76">
    <point x="5.5" y="176.5" pressure="0.91"/>
    <point x="4.35" y="178.93" pressure="0.91"/>
  </stroke>
  <stroke id="1020" atlas="0" sx="1627" sy="196" w="16" h="8" x="229" y="0" layer="0" colour="#A89B9A" size="10.76">
    <point x="237.5" y="0.5" pressure="0.91"/>
    <point x="236.58" y="0.0" pressure="0.91"/>
  </stroke>
  <stroke id="1021" atlas="0" sx="990" sy="19" w="17" h="18" x="250" y="4" layer="0" colour="#492E07" size="10.76">
    <point x="259.5" y="14.5" pressure="0.91"/>
    <point x="257.76" y="12.45" pressure="0.91"/>
  </stroke>
  <stroke id="1022" atlas="0" sx="1008" sy="19" w="17" h="18" x="100" y="198" layer="0" colour="#FF8152" size="10.76">
    <point x="109.5" y="208.5" pressure="0.91"/>
    <point x="107.97" y="206.29" pressure="0.91"/>
  </stroke>
  <stroke id="1023" atlas="0" sx="551" sy="113" w="18" h="17" x="133" y="19" layer="0" colour="#B6AE78" size="10.76">
    <point x="140.5" y="26.5" pressure="0.91"/>
    <point x="142.6" y="28.18" pressure="0.91"/>
  </stroke>
  <stroke id="1024" atlas="0" sx="251" sy="131" w="8" h="17" x="0" y="156" layer="0" colour="#7A0D36" size="10.76">
    <point x="0.5" y="163.5" pressure="0.91"/>
    <point x="0.0" y="165.18" pressure="0.91"/>
  </stroke>
  <stroke id="1025" atlas="0" sx="570" sy="113" w="18" h="17" x="144" y="180" layer="0" colour="#9A6B66" size="10.76">
    <point x="154.5" y="189.5" pressure="0.91"/>
    <point x="152.28" y="187.97" pressure="0.91"/>
  </stroke>
  <stroke id="1026" atlas="0" sx="589" sy="113" w="18" h="17" x="113" y="55" layer="0" colour="#AA927A" size="10.76">
    <point x="123.5" y="64.5" pressure="0.91"/>
    <point x="121.2" y="63.1" pressure="0.91"/>
  </stroke>
  <stroke id="1027" atlas="0" sx="1026" sy="19" w="17" h="18" x="86" y="55" layer="0" colour="#AFA59C" size="10.76">
    <point x="95.5" y="65.5" pressure="0.91"/>
    <point x="94.28" y="63.1" pressure="0.91"/>
  </stroke>
  <stroke id="1028" atlas="0" sx="136" sy="76" w="16" h="18" x="208" y="208" layer="0" colour="#AC3015" size="10.76">
    <point x="215.5" y="215.5" pressure="0.91"/>
    <point x="216.41" y="218.03" pressure="0.91"/>
  </stroke>
  <stroke id="1029" atlas="0" sx="1539" sy="149" w="18" h="16" x="106" y="220" layer="0" colour="#957EA9" size="10.76">
    <point x="116.5" y="228.5" pressure="0.91"/>
    <point x="113.87" y="227.91" pressure="0.91"/>
  </stroke>
  <stroke id="1030" atlas="0" sx="153" sy="76" w="16" h="18" x="265" y="55" layer="0" colour="#867B72" size="10.76">
    <point x="272.5" y="62.5" pressure="0.91"/>
    <point x="272.77" y="65.18" pressure="0.91"/>
  </stroke>
  <stroke id="1031" atlas="0" sx="608" sy="113" w="18" h="17" x="138" y="41" layer="0" colour="#928251" size="10.76">
    <point x="148.5" y="50.5" pressure="0.91"/>
    <point x="146.03" y="49.44" pressure="0.91"/>
  </stroke>
  <stroke id="1032" atlas="0" sx="1961" sy="113" w="17" h="17" x="283" y="36" layer="0" colour="#B7B6B8" size="10.76">
    <point x="292.5" y="45.5" pressure="0.91"/>
    <point x="290.58" y="43.61" pressure="0.91"/>
  </stroke>
  <stroke id="1033" atlas="0" sx="1558" sy="149" w="18" h="16" x="60" y="204" layer="0" colour="#E86A39" size="10.76">
    <point x="67.5" y="211.5" pressure="0.91"/>
    <point x="70.07" y="212.29" pressure="0.91"/>
  </stroke>
  <stroke id="1034" atlas="0" sx="170" sy="76" w="16" h="18" x="189" y="161" layer="0" colour="#A95632" size="10.76">
    <point x="196.5" y="168.5" pressure="0.91"/>
    <point x="197.16" y="171.11" pressure="0.91"/>
  </stroke>
  <stroke id="1035" atlas="0" sx="187" sy="76" w="16" h="18" x="2" y="174" layer="0" colour="#83122F" size="10.76">
    <point x="9.5" y="184.5" pressure="0.91"/>
    <point x="9.56" y="181.81" pressure="0.91"/>
  </stroke>
  <stroke id="1036" atlas="0" sx="627" sy="113" w="18" h="17" x="198" y="15" layer="0" colour="#E3DBD2" size="10.76">
    <point x="208.5" y="24.5" pressure="0.91"/>
    <point x="206.44" y="22.77" pressure="0.91"/>
  </stroke>
  <stroke id="1037" atlas="0" sx="646" sy="113" w="18" h="17" x="104" y="171" layer="0" colour="#C4402A" size="10.76">
    <point x="114.5" y="180.5" pressure="0.91"/>
    <point x="112.26" y="179.01" pressure="0.91"/>
  </stroke>
  <stroke id="1038" atlas="0" sx="1044" sy="19" w="17" h="18" x="18" y="164" layer="0" colour="#A66252" size="10.76">
    <point x="25.5" y="171.5" pressure="0.91"/>
    <point x="26.93" y="173.78" pressure="0.91"/>
  </stroke>
  <stroke id="1039" atlas="0" sx="1062" sy="19" w="17" h="18" x="90" y="76" layer="0" colour="#C1BBBB" size="10.76">
    <point x="99.5" y="83.5" pressure="0.91"/>
    <point x="97.77" y="85.56" pressure="0.91"/>
  </stroke>
  <stroke id="1040" atlas="0" sx="1577" sy="149" w="18" h="16" x="210" y="76" layer="0" colour="#FDEDE4" size="10.76">
    <point x="220.5" y="84.5" pressure="0.91"/>
    <point x="217.83" y="84.19" pressure="0.91"/>
  </stroke>
  <stroke id="1041" atlas="0" sx="665" sy="113" w="18" h="17" x="155" y="158" layer="0" colour="#403A3D" size="10.76">
    <point x="162.5" y="167.5" pressure="0.91"/>
    <point x="164.58" y="165.8" pressure="0.91"/>
  </stroke>
  <stroke id="1042" atlas="0" sx="204" sy="76" w="16" h="18" x="128" y="123" layer="0" colour="#1F130D" size="10.76">
    <point x="135.5" y="133.5" pressure="0.91"/>
    <point x="135.58" y="130.81" pressure="0.91"/>
  </stroke>
  <stroke id="1043" atlas="0" sx="684" sy="113" w="18" h="17" x="144" y="100" layer="0" colour="#6C5B41" size="10.76">
    <point x="151.5" y="109.5" pressure="0.91"/>
    <point x="153.75" y="108.02" pressure="0.91"/>
  </stroke>
  <stroke id="1044" atlas="0" sx="221" sy="76" w="16" h="18" x="208" y="178" layer="0" colour="#BA3D3C" size="10.76">
    <point x="215.5" y="185.5" pressure="0.91"/>
    <point x="216.29" y="188.07" pressure="0.91"/>
  </stroke>
  <stroke id="1045" atlas="0" sx="1080" sy="19" w="17" h="18" x="290" y="72" layer="0" colour="#C4C1BC" size="10.76">
    <point x="299.5" y="82.5" pressure="0.91"/>
    <point x="298.37" y="80.06" pressure="0.91"/>
  </stroke>
  <stroke id="1046" atlas="0" sx="703" sy="113" w="18" h="17" x="178" y="73" layer="0" colour="#DCCECA" size="10.76">
    <point x="188.5" y="82.5" pressure="0.91"/>
    <point x="186.48" y="80.73" pressure="0.91"/>
  </stroke>
  <stroke id="1047" atlas="0" sx="1596" sy="149" w="18" h="16" x="147" y="0" layer="0" colour="#EDE4E4" size="10.76">
    <point x="154.5" y="6.5" pressure="0.91"/>
    <point x="156.92" y="7.68" pressure="0.91"/>
  </stroke>
  <stroke id="1048" atlas="0" sx="722" sy="113" w="18" h="17" x="230" y="131" layer="0" colour="#E4DFE5" size="10.76">
    <point x="237.5" y="140.5" pressure="0.91"/>
    <point x="239.57" y="138.79" pressure="0.91"/>
  </stroke>
  <stroke id="1049" atlas="0" sx="1098" sy="19" w="17" h="18" x="4" y="0" layer="0" colour="#231A38" size="10.76">
    <point x="13.5" y="7.5" pressure="0.91"/>
    <point x="11.99" y="9.72" pressure="0.91"/>
  </stroke>
  <stroke id="1050" atlas="0" sx="238" sy="76" w="16" h="18" x="227" y="33" layer="0" colour="#AEA4A3" size="10.76">
    <point x="235.5" y="40.5" pressure="0.91"/>
    <point x="235.32" y="43.18" pressure="0.91"/>
  </stroke>
  <stroke id="1051" atlas="0" sx="255" sy="76" w="16" h="18" x="301" y="14" layer="0" colour="#7E797B" size="10.76">
    <point x="309.5" y="24.5" pressure="0.91"/>
    <point x="309.05" y="21.85" pressure="0.91"/>
  </stroke>
  <stroke id="1052" atlas="0" sx="1615" sy="149" w="18" h="16" x="141" y="106" layer="0" colour="#5F553C" size="10.76">
    <point x="148.5" y="114.5" pressure="0.91"/>
    <point x="151.07" y="113.69" pressure="0.91"/>
  </stroke>
  <stroke id="1053" atlas="0" sx="272" sy="76" w="16" h="18" x="126" y="185" layer="0" colour="#D63538" size="10.76">
    <point x="134.5" y="192.5" pressure="0.91"/>
    <point x="134.27" y="195.18" pressure="0.91"/>
  </stroke>
  <stroke id="1054" atlas="0" sx="289" sy="76" w="16" h="18" x="24" y="3" layer="0" colour="#B8B2AC" size="10.76">
    <point x="31.5" y="10.5" pressure="0.91"/>
    <point x="32.14" y="13.11" pressure="0.91"/>
  </stroke>
  <stroke id="1055" atlas="0" sx="275" sy="166" w="8" h="16" x="312" y="103" layer="0" colour="#D3D1C5" size="10.76">
    <point x="319.5" y="111.5" pressure="0.91"/>
    <point x="319.99" y="110.67" pressure="0.91"/>
  </stroke>
  <stroke id="1056" atlas="0" sx="306" sy="76" w="16" h="18" x="179" y="39" layer="0" colour="#8F7767" size="10.76">
    <point x="186.5" y="46.5" pressure="0.91"/>
    <point x="187.26" y="49.08" pressure="0.91"/>
  </stroke>
  <stroke id="1057" atlas="0" sx="323" sy="76" w="16" h="18" x="137" y="47" layer="0" colour="#D9B6A9" size="10.76">
    <point x="144.5" y="57.5" pressure="0.91"/>
    <point x="145.46" y="54.99" pressure="0.91"/>
  </stroke>
  <stroke id="1058" atlas="0" sx="1634" sy="149" w="18" h="16" x="139" y="68" layer="0" colour="#BE977E" size="10.76">
    <point x="146.5" y="75.5" pressure="0.91"/>
    <point x="149.15" y="75.95" pressure="0.91"/>
  </stroke>
  <stroke id="1059" atlas="0" sx="1116" sy="19" w="17" h="18" x="123" y="54" layer="0" colour="#B0877A" size="10.76">
    <point x="130.5" y="61.5" pressure="0.91"/>
    <point x="132.16" y="63.61" pressure="0.91"/>
  </stroke>
  <stroke id="1060" atlas="0" sx="1653" sy="149" w="18" h="16" x="247" y="166" layer="0" colour="#706658" size="10.76">
    <point x="254.5" y="173.5" pressure="0.91"/>
    <point x="257.02" y="174.43" pressure="0.91"/>
  </stroke>
  <stroke id="1061" atlas="0" sx="1979" sy="113" w="17" h="17" x="300" y="40" layer="0" colour="#A1A0A3" size="10.76">
    <point x="309.5" y="49.5" pressure="0.91"/>
    <point x="307.49" y="47.71" pressure="0.91"/>
  </stroke>
  <stroke id="1062" atlas="0" sx="1672" sy="149" w="18" h="16" x="111" y="39" layer="0" colour="#B69B6A" size="10.76">
    <point x="121.5" y="47.5" pressure="0.91"/>
    <point x="118.81" y="47.47" pressure="0.91"/>
  </stroke>
  <stroke id="1063" atlas="0" sx="741" sy="113" w="18" h="17" x="181" y="218" layer="0" colour="#7F7986" size="10.76">
    <point x="188.5" y="225.5" pressure="0.91"/>
    <point x="190.94" y="226.63" pressure="0.91"/>
  </stroke>
  <stroke id="1064" atlas="0" sx="760" sy="113" w="18" h="17" x="139" y="12" layer="0" colour="#B19C7A" size="10.76">
    <point x="146.5" y="21.5" pressure="0.91"/>
    <point x="148.81" y="20.12" pressure="0.91"/>
  </stroke>
  <stroke id="1065" atlas="0" sx="1691" sy="149" w="18" h="16" x="162" y="25" layer="0" colour="#6D6524" size="10.76">
    <point x="169.5" y="33.5" pressure="0.91"/>
    <point x="172.12" y="32.88" pressure="0.91"/>
  </stroke>
  <stroke id="1066" atlas="0" sx="1479" sy="166" w="16" h="12" x="142" y="228" layer="0" colour="#F5BC8F" size="10.76">
    <point x="150.5" y="235.5" pressure="0.91"/>
    <point x="150.46" y="238.19" pressure="0.91"/>
  </stroke>
  <stroke id="1067" atlas="0" sx="1134" sy="19" w="17" h="18" x="189" y="85" layer="0" colour="#F8F1E5" size="10.76">
    <point x="198.5" y="95.5" pressure="0.91"/>
    <point x="197.36" y="93.06" pressure="0.91"/>
  </stroke>
  <stroke id="1068" atlas="0" sx="779" sy="113" w="18" h="17" x="264" y="146" layer="0" colour="#B2A5A1" size="10.76">
    <point x="271.5" y="155.5" pressure="0.91"/>
    <point x="273.9" y="154.28" pressure="0.91"/>
  </stroke>
  <stroke id="1069" atlas="0" sx="340" sy="76" w="16" h="18" x="229" y="185" layer="0" colour="#000000" size="10.76">
    <point x="236.5" y="195.5" pressure="0.91"/>
    <point x="236.77" y="192.82" pressure="0.91"/>
  </stroke>
  <stroke id="1070" atlas="0" sx="1710" sy="149" w="18" h="16" x="165" y="3" layer="0" colour="#DED3D4" size="10.76">
    <point x="172.5" y="11.5" pressure="0.91"/>
    <point x="175.07" y="10.71" pressure="0.91"/>
  </stroke>
  <stroke id="1071" atlas="0" sx="1729" sy="149" w="18" h="16" x="155" y="178" layer="0" colour="#4D290E" size="10.76">
    <point x="165.5" y="185.5" pressure="0.91"/>
    <point x="162.95" y="186.35" pressure="0.91"/>
  </stroke>
  <stroke id="1072" atlas="0" sx="357" sy="76" w="16" h="18" x="209" y="123" layer="0" colour="#C1BCBD" size="10.76">
    <point x="217.5" y="133.5" pressure="0.91"/>
    <point x="217.47" y="130.81" pressure="0.91"/>
  </stroke>
  <stroke id="1073" atlas="0" sx="54" sy="131" w="16" h="17" x="24" y="223" layer="0" colour="#EA7F5C" size="10.76">
    <point x="31.5" y="233.5" pressure="0.91"/>
    <point x="32.23" y="230.91" pressure="0.91"/>
  </stroke>
  <stroke id="1074" atlas="0" sx="1152" sy="19" w="17" h="18" x="41" y="95" layer="0" colour="#A47C70" size="10.76">
    <point x="48.5" y="102.5" pressure="0.91"/>
    <point x="49.99" y="104.74" pressure="0.91"/>
  </stroke>
  <stroke id="1075" atlas="0" sx="1748" sy="149" w="18" h="16" x="126" y="222" layer="0" colour="#CB8042" size="10.76">
    <point x="133.5" y="229.5" pressure="0.91"/>
    <point x="136.09" y="230.22" pressure="0.91"/>
  </stroke>
  <stroke id="1076" atlas="0" sx="1997" sy="113" w="17" h="17" x="85" y="119" layer="0" colour="#A6A29E" size="10.76">
    <point x="94.5" y="128.5" pressure="0.91"/>
    <point x="92.66" y="126.54" pressure="0.91"/>
  </stroke>
  <stroke id="1077" atlas="0" sx="1170" sy="19" w="17" h="18" x="75" y="67" layer="0" colour="#9F9B96" size="10.76">
    <point x="84.5" y="74.5" pressure="0.91"/>
    <point x="83.02" y="76.75" pressure="0.91"/>
  </stroke>
  <stroke id="1078" atlas="0" sx="1303" sy="196" w="18" h="10" x="59" y="230" layer="0" colour="#EE3430" size="10.76">
    <point x="66.5" y="237.5" pressure="0.91"/>
    <point x="69.19" y="237.55" pressure="0.91"/>
  </stroke>
  <stroke id="1079" atlas="0" sx="374" sy="76" w="16" h="18" x="186" y="91" layer="0" colour="#C5BDB7" size="10.76">
    <point x="193.5" y="101.5" pressure="0.91"/>
    <point x="193.62" y="98.81" pressure="0.91"/>
  </stroke>
  <stroke id="1080" atlas="0" sx="1767" sy="149" w="18" h="16" x="140" y="139" layer="0" colour="#010000" size="10.76">
    <point x="150.5" y="147.5" pressure="0.91"/>
    <point x="147.82" y="147.24" pressure="0.91"/>
  </stroke>
  <stroke id="1081" atlas="0" sx="1188" sy="19" w="17" h="18" x="192" y="22" layer="0" colour="#D3C8C4" size="10.76">
    <point x="199.5" y="29.5" pressure="0.91"/>
    <point x="200.53" y="31.98" pressure="0.91"/>
  </stroke>
  <stroke id="1082" atlas="0" sx="1786" sy="149" w="18" h="16" x="75" y="28" layer="0" colour="#B6A9A3" size="10.76">
    <point x="82.5" y="35.5" pressure="0.91"/>
    <point x="85.18" y="35.68" pressure="0.91"/>
  </stroke>
  <stroke id="1083" atlas="0" sx="391" sy="76" w="16" h="18" x="276" y="70" layer="0" colour="#BDB6B2" size="10.76">
    <point x="283.5" y="77.5" pressure="0.91"/>
    <point x="283.57" y="80.19" pressure="0.91"/>
  </stroke>
  <stroke id="1084" atlas="0" sx="207" sy="166" w="11" h="16" x="309" y="31" layer="0" colour="#7C7B7D" size="10.76">
    <point x="319.5" y="39.5" pressure="0.91"/>
    <point x="316.84" y="39.09" pressure="0.91"/>
  </stroke>
  <stroke id="1085" atlas="0" sx="1206" sy="19" w="17" h="18" x="9" y="106" layer="0" colour="#B0979A" size="10.76">
    <point x="18.5" y="116.5" pressure="0.91"/>
    <point x="16.91" y="114.33" pressure="0.91"/>
  </stroke>
  <stroke id="1086" atlas="0" sx="408" sy="76" w="16" h="18" x="216" y="146" layer="0" colour="#C7C3C6" size="10.76">
    <point x="223.5" y="156.5" pressure="0.91"/>
    <point x="224.32" y="153.94" pressure="0.91"/>
  </stroke>
  <stroke id="1087" atlas="0" sx="1805" sy="149" w="18" h="16" x="131" y="114" layer="0" colour="#050503" size="10.76">
    <point x="138.5" y="121.5" pressure="0.91"/>
    <point x="141.19" y="121.6" pressure="0.91"/>
  </stroke>
  <stroke id="1088" atlas="0" sx="1224" sy="19" w="17" h="18" x="299" y="29" layer="0" colour="#A2A1A3" size="10.76">
    <point x="308.5" y="39.5" pressure="0.91"/>
    <point x="307.02" y="37.25" pressure="0.91"/>
  </stroke>
  <stroke id="1089" atlas="0" sx="425" sy="76" w="16" h="18" x="5" y="158" layer="0" colour="#67120D" size="10.76">
    <point x="12.5" y="168.5" pressure="0.91"/>
    <point x="12.62" y="165.81" pressure="0.91"/>
  </stroke>
  <stroke id="1090" atlas="0" sx="1501" sy="196" w="16" h="9" x="153" y="0" layer="0" colour="#C6BEC0" size="10.76">
    <point x="161.5" y="1.5" pressure="0.91"/>
    <point x="161.16" y="0.0" pressure="0.91"/>
  </stroke>
  <stroke id="1091" atlas="0" sx="442" sy="76" w="16" h="18" x="182" y="25" layer="0" colour="#EFE3E2" size="10.76">
    <point x="189.5" y="32.5" pressure="0.91"/>
    <point x="189.89" y="35.16" pressure="0.91"/>
  </stroke>
  <stroke id="1092" atlas="0" sx="459" sy="76" w="16" h="18" x="145" y="126" layer="0" colour="#000000" size="10.76">
    <point x="152.5" y="136.5" pressure="0.91"/>
    <point x="153.4" y="133.97" pressure="0.91"/>
  </stroke>
  <stroke id="1093" atlas="0" sx="798" sy="113" w="18" h="17" x="146" y="55" layer="0" colour="#715C4D" size="10.76">
    <point x="156.5" y="64.5" pressure="0.91"/>
    <point x="154.28" y="62.99" pressure="0.91"/>
  </stroke>
  <stroke id="1094" atlas="0" sx="1242" sy="19" w="17" h="18" x="38" y="175" layer="0" colour="#D15B3D" size="10.76">
    <point x="45.5" y="182.5" pressure="0.91"/>
    <point x="47.17" y="184.61" pressure="0.91"/>
  </stroke>
  <stroke id="1095" atlas="0" sx="1260" sy="19" w="17" h="18" x="87" y="139" layer="0" colour="#5D4D53" size="10.76">
    <point x="94.5" y="146.5" pressure="0.91"/>
    <point x="96.27" y="148.53" pressure="0.91"/>
  </stroke>
  <stroke id="1096" atlas="0" sx="476" sy="76" w="16" h="18" x="245" y="71" layer="0" colour="#999794" size="10.76">
    <point x="252.5" y="81.5" pressure="0.91"/>
    <point x="252.58" y="78.81" pressure="0.91"/>
  </stroke>
  <stroke id="1097" atlas="0" sx="740" sy="166" w="18" h="15" x="52" y="0" layer="0" colour="#969393" size="10.76">
    <point x="62.5" y="5.5" pressure="0.91"/>
    <point x="60.33" y="7.09" pressure="0.91"/>
  </stroke>
  <stroke id="1098" atlas="0" sx="817" sy="113" w="18" h="17" x="69" y="13" layer="0" colour="#E5DAD1" size="10.76">
    <point x="79.5" y="20.5" pressure="0.91"/>
    <point x="77.27" y="22.0" pressure="0.91"/>
  </stroke>
  <stroke id="1099" atlas="0" sx="836" sy="113" w="18" h="17" x="46" y="134" layer="0" colour="#CA4551" size="10.76">
    <point x="56.5" y="141.5" pressure="0.91"/>
    <point x="54.46" y="143.26" pressure="0.91"/>
  </stroke>
  <stroke id="1100" atlas="0" sx="493" sy="76" w="16" h="18" x="263" y="91" layer="0" colour="#413626" size="10.76">
    <point x="270.5" y="98.5" pressure="0.91"/>
    <point x="270.64" y="101.19" pressure="0.91"/>
  </stroke>
  <stroke id="1101" atlas="0" sx="906" sy="76" w="15" h="18" x="286" y="112" layer="0" colour="#BAAFA9" size="10.76">
    <point x="293.5" y="122.5" pressure="0.91"/>
    <point x="293.51" y="119.81" pressure="0.91"/>
  </stroke>
  <stroke id="1102" atlas="0" sx="1824" sy="149" w="18" h="16" x="8" y="202" layer="0" colour="#C77B70" size="10.76">
    <point x="18.5" y="209.5" pressure="0.91"/>
    <point x="15.81" y="209.65" pressure="0.91"/>
  </stroke>
  <stroke id="1103" atlas="0" sx="814" sy="166" w="17" h="15" x="64" y="225" layer="0" colour="#C57D2C" size="10.76">
    <point x="71.5" y="234.5" pressure="0.91"/>
    <point x="73.51" y="232.71" pressure="0.91"/>
  </stroke>
  <stroke id="1104" atlas="0" sx="1278" sy="19" w="17" h="18" x="35" y="92" layer="0" colour="#9A3B49" size="10.76">
    <point x="42.5" y="99.5" pressure="0.91"/>
    <point x="44.06" y="101.69" pressure="0.91"/>
  </stroke>
  <stroke id="1105" atlas="0" sx="1843" sy="149" w="18" h="16" x="37" y="195" layer="0" colour="#BF402F" size="10.76">
    <point x="47.5" y="203.5" pressure="0.91"/>
    <point x="44.84" y="203.1" pressure="0.91"/>
  </stroke>
  <stroke id="1106" atlas="0" sx="1609" sy="183" w="16" h="11" x="9" y="0" layer="0" colour="#2D2352" size="10.76">
    <point x="17.5" y="0.5" pressure="0.91"/>
    <point x="17.25" y="3.18" pressure="0.91"/>
  </stroke>
  <stroke id="1107" atlas="0" sx="1296" sy="19" w="17" h="18" x="178" y="165" layer="0" colour="#772511" size="10.76">
    <point x="187.5" y="172.5" pressure="0.91"/>
    <point x="186.37" y="174.94" pressure="0.91"/>
  </stroke>
  <stroke id="1108" atlas="0" sx="1314" sy="19" w="17" h="18" x="59" y="3" layer="0" colour="#BAB2AE" size="10.76">
    <point x="68.5" y="13.5" pressure="0.91"/>
    <point x="67.16" y="11.17" pressure="0.91"/>
  </stroke>
  <stroke id="1109" atlas="0" sx="510" sy="76" w="16" h="18" x="278" y="163" layer="0" colour="#88807A" size="10.76">
    <point x="285.5" y="170.5" pressure="0.91"/>
    <point x="286.36" y="173.05" pressure="0.91"/>
  </stroke>
  <stroke id="1110" atlas="0" sx="832" sy="166" w="17" h="15" x="193" y="225" layer="0" colour="#4D2A2E" size="10.76">
    <point x="200.5" y="235.5" pressure="0.91"/>
    <point x="202.1" y="233.34" pressure="0.91"/>
  </stroke>
  <stroke id="1111" atlas="0" sx="527" sy="76" w="16" h="18" x="278" y="60" layer="0" colour="#B6AEAD" size="10.76">
    <point x="286.5" y="67.5" pressure="0.91"/>
    <point x="286.42" y="70.19" pressure="0.91"/>
  </stroke>
  <stroke id="1112" atlas="0" sx="544" sy="76" w="16" h="18" x="152" y="141" layer="0" colour="#000000" size="10.76">
    <point x="160.5" y="148.5" pressure="0.91"/>
    <point x="159.94" y="151.13" pressure="0.91"/>
  </stroke>
  <stroke id="1113" atlas="0" sx="115" sy="131" w="13" h="17" x="307" y="115" layer="0" colour="#B3ADA3" size="10.76">
    <point x="314.5" y="124.5" pressure="0.91"/>
    <point x="316.72" y="122.98" pressure="0.91"/>
  </stroke>
  <stroke id="1114" atlas="0" sx="1862" sy="149" w="18" h="16" x="86" y="206" layer="0" colour="#C78547" size="10.76">
    <point x="93.5" y="214.5" pressure="0.91"/>
    <point x="96.15" y="214.02" pressure="0.91"/>
  </stroke>
  <stroke id="1115" atlas="0" sx="561" sy="76" w="16" h="18" x="127" y="22" layer="0" colour="#AB8366" size="10.76">
    <point x="134.5" y="29.5" pressure="0.91"/>
    <point x="135.44" y="32.02" pressure="0.91"/>
  </stroke>
  <stroke id="1116" atlas="0" sx="855" sy="113" w="18" h="17" x="77" y="36" layer="0" colour="#BCAFA8" size="10.76">
    <point x="84.5" y="43.5" pressure="0.91"/>
    <point x="86.6" y="45.18" pressure="0.91"/>
  </stroke>
  <stroke id="1117" atlas="0" sx="2015" sy="113" w="17" h="17" x="31" y="213" layer="0" colour="#DF5B4B" size="10.76">
    <point x="38.5" y="220.5" pressure="0.91"/>
    <point x="40.47" y="222.33" pressure="0.91"/>
  </stroke>
  <stroke id="1118" atlas="0" sx="874" sy="113" w="18" h="17" x="97" y="53" layer="0" colour="#38260A" size="10.76">
    <point x="104.5" y="62.5" pressure="0.91"/>
    <point x="106.6" y="60.82" pressure="0.91"/>
  </stroke>
  <stroke id="1119" atlas="0" sx="1332" sy="19" w="17" h="18" x="226" y="117" layer="0" colour="#DFDCE3" size="10.76">
    <point x="235.5" y="124.5" pressure="0.91"/>
    <point x="234.22" y="126.87" pressure="0.91"/>
  </stroke>
  <stroke id="1120" atlas="0" sx="893" sy="113" w="18" h="17" x="71" y="47" layer="0" colour="#B3ABA5" size="10.76">
    <point x="81.5" y="56.5" pressure="0.91"/>
    <point x="79.08" y="55.32" pressure="0.91"/>
  </stroke>
  <stroke id="1121" atlas="0" sx="1350" sy="19" w="17" h="18" x="295" y="45" layer="0" colour="#A8A7A9" size="10.76">
    <point x="304.5" y="55.5" pressure="0.91"/>
    <point x="302.76" y="53.45" pressure="0.91"/>
  </stroke>
  <stroke id="1122" atlas="0" sx="1881" sy="149" w="18" h="16" x="15" y="210" layer="0" colour="#E39278" size="10.76">
    <point x="25.5" y="218.5" pressure="0.91"/>
    <point x="22.82" y="218.29" pressure="0.91"/>
  </stroke>
  <stroke id="1123" atlas="0" sx="0" sy="131" w="17" h="17" x="288" y="55" layer="0" colour="#CBC6C6" size="10.76">
    <point x="297.5" y="64.5" pressure="0.91"/>
    <point x="295.68" y="62.52" pressure="0.91"/>
  </stroke>
  <stroke id="1124" atlas="0" sx="578" sy="76" w="16" h="18" x="66" y="65" layer="0" colour="#CDC7BE" size="10.76">
    <point x="74.5" y="72.5" pressure="0.91"/>
    <point x="73.9" y="75.12" pressure="0.91"/>
  </stroke>
  <stroke id="1125" atlas="0" sx="595" sy="76" w="16" h="18" x="269" y="7" layer="0" colour="#BFB7AE" size="10.76">
    <point x="276.5" y="14.5" pressure="0.91"/>
    <point x="276.92" y="17.16" pressure="0.91"/>
  </stroke>
  <stroke id="1126" atlas="0" sx="612" sy="76" w="16" h="18" x="274" y="107" layer="0" colour="#ACA9A0" size="10.76">
    <point x="281.5" y="114.5" pressure="0.91"/>
    <point x="282.09" y="117.12" pressure="0.91"/>
  </stroke>
  <stroke id="1127" atlas="0" sx="18" sy="131" w="17" h="17" x="282" y="69" layer="0" colour="#C0BAB7" size="10.76">
    <point x="291.5" y="78.5" pressure="0.91"/>
    <point x="289.57" y="76.62" pressure="0.91"/>
  </stroke>
  <stroke id="1128" atlas="0" sx="945" sy="166" w="12" h="15" x="308" y="189" layer="0" colour="#1A1A1A" size="10.76">
    <point x="315.5" y="196.5" pressure="0.91"/>
    <point x="318.19" y="196.5" pressure="0.91"/>
  </stroke>
  <stroke id="1129" atlas="0" sx="629" sy="76" w="16" h="18" x="303" y="20" layer="0" colour="#807B7C" size="10.76">
    <point x="311.5" y="30.5" pressure="0.91"/>
    <point x="310.61" y="27.96" pressure="0.91"/>
  </stroke>
  <stroke id="1130" atlas="0" sx="1900" sy="149" w="18" h="16" x="245" y="210" layer="0" colour="#EBE8E5" size="10.76">
    <point x="255.5" y="218.5" pressure="0.91"/>
    <point x="252.81" y="218.39" pressure="0.91"/>
  </stroke>
  <stroke id="1131" atlas="0" sx="759" sy="166" w="18" h="15" x="300" y="190" layer="0" colour="#212121" size="10.76">
    <point x="307.5" y="197.5" pressure="0.91"/>
    <point x="310.19" y="197.5" pressure="0.91"/>
  </stroke>
  <stroke id="1132" atlas="0" sx="1919" sy="149" w="18" h="16" x="243" y="155" layer="0" colour="#363230" size="10.76">
    <point x="253.5" y="162.5" pressure="0.91"/>
    <point x="250.86" y="163.02" pressure="0.91"/>
  </stroke>
  <stroke id="1133" atlas="0" sx="1368" sy="19" w="17" h="18" x="202" y="95" layer="0" colour="#C0B2B1" size="10.76">
    <point x="209.5" y="102.5" pressure="0.91"/>
    <point x="211.01" y="104.73" pressure="0.91"/>
  </stroke>
  <stroke id="1134" atlas="0" sx="912" sy="113" w="18" h="17" x="104" y="194" layer="0" colour="#C64536" size="10.76">
    <point x="114.5" y="203.5" pressure="0.91"/>
    <point x="112.47" y="201.73" pressure="0.91"/>
  </stroke>
  <stroke id="1135" atlas="0" sx="1938" sy="149" w="18" h="16" x="172" y="30" layer="0" colour="#5E5525" size="10.76">
    <point x="179.5" y="37.5" pressure="0.91"/>
    <point x="182.0" y="38.48" pressure="0.91"/>
  </stroke>
  <stroke id="1136" atlas="0" sx="1386" sy="19" w="17" h="18" x="59" y="106" layer="0" colour="#DBD9DD" size="10.76">
    <point x="66.5" y="116.5" pressure="0.91"/>
    <point x="67.67" y="114.08" pressure="0.91"/>
  </stroke>
  <stroke id="1137" atlas="0" sx="1404" sy="19" w="17" h="18" x="77" y="92" layer="0" colour="#7A767F" size="10.76">
    <point x="84.5" y="102.5" pressure="0.91"/>
    <point x="86.2" y="100.41" pressure="0.91"/>
  </stroke>
  <stroke id="1138" atlas="0" sx="931" sy="113" w="18" h="17" x="274" y="220" layer="0" colour="#ABA5A4" size="10.76">
    <point x="284.5" y="229.5" pressure="0.91"/>
    <point x="282.45" y="227.75" pressure="0.91"/>
  </stroke>
  <stroke id="1139" atlas="0" sx="1957" sy="149" w="18" h="16" x="191" y="186" layer="0" colour="#E33F46" size="10.76">
    <point x="198.5" y="193.5" pressure="0.91"/>
    <point x="201.18" y="193.67" pressure="0.91"/>
  </stroke>
  <stroke id="1140" atlas="0" sx="228" sy="131" w="11" h="17" x="0" y="50" layer="0" colour="#3C245D" size="10.76">
    <point x="3.5" y="59.5" pressure="0.91"/>
    <point x="1.54" y="57.65" pressure="0.91"/>
  </stroke>
  <stroke id="1141" atlas="0" sx="950" sy="113" w="18" h="17" x="55" y="148" layer="0" colour="#CD694D" size="10.76">
    <point x="62.5" y="155.5" pressure="0.91"/>
    <point x="64.88" y="156.75" pressure="0.91"/>
  </stroke>
  <stroke id="1142" atlas="0" sx="969" sy="113" w="18" h="17" x="156" y="166" layer="0" colour="#30181B" size="10.76">
    <point x="163.5" y="175.5" pressure="0.91"/>
    <point x="165.92" y="174.32" pressure="0.91"/>
  </stroke>
  <stroke id="1143" atlas="0" sx="988" sy="113" w="18" h="17" x="162" y="156" layer="0" colour="#443E3D" size="10.76">
    <point x="169.5" y="165.5" pressure="0.91"/>
    <point x="171.85" y="164.19" pressure="0.91"/>
  </stroke>
  <stroke id="1144" atlas="0" sx="1422" sy="19" w="17" h="18" x="21" y="105" layer="0" colour="#3D080D" size="10.76">
    <point x="30.5" y="115.5" pressure="0.91"/>
    <point x="29.01" y="113.26" pressure="0.91"/>
  </stroke>
  <stroke id="1145" atlas="0" sx="1440" sy="19" w="17" h="18" x="10" y="7" layer="0" colour="#1D1A29" size="10.76">
    <point x="17.5" y="14.5" pressure="0.91"/>
    <point x="19.03" y="16.71" pressure="0.91"/>
  </stroke>
  <stroke id="1146" atlas="0" sx="646" sy="76" w="16" h="18" x="79" y="118" layer="0" colour="#706D67" size="10.76">
    <point x="87.5" y="125.5" pressure="0.91"/>
    <point x="87.08" y="128.16" pressure="0.91"/>
  </stroke>
  <stroke id="1147" atlas="0" sx="922" sy="76" w="15" h="18" x="210" y="9" layer="0" colour="#ECDFDB" size="10.76">
    <point x="217.5" y="16.5" pressure="0.91"/>
    <point x="217.49" y="19.19" pressure="0.91"/>
  </stroke>
  <stroke id="1148" atlas="0" sx="663" sy="76" w="16" h="18" x="243" y="6" layer="0" colour="#726A30" size="10.76">
    <point x="251.5" y="16.5" pressure="0.91"/>
    <point x="250.61" y="13.96" pressure="0.91"/>
  </stroke>
  <stroke id="1149" atlas="0" sx="680" sy="76" w="16" h="18" x="280" y="139" layer="0" colour="#9F9592" size="10.76">
    <point x="287.5" y="146.5" pressure="0.91"/>
    <point x="288.07" y="149.13" pressure="0.91"/>
  </stroke>
  <stroke id="1150" atlas="0" sx="1976" sy="149" w="18" h="16" x="64" y="46" layer="0" colour="#D8D1C5" size="10.76">
    <point x="74.5" y="53.5" pressure="0.91"/>
    <point x="71.88" y="54.09" pressure="0.91"/>
  </stroke>
  <stroke id="1151" atlas="0" sx="1496" sy="166" w="16" h="12" x="89" y="0" layer="0" colour="#D6C9C9" size="10.76">
    <point x="97.5" y="1.5" pressure="0.91"/>
    <point x="96.51" y="4.0" pressure="0.91"/>
  </stroke>
  <stroke id="1152" atlas="0" sx="697" sy="76" w="16" h="18" x="276" y="16" layer="0" colour="#A29999" size="10.76">
    <point x="283.5" y="26.5" pressure="0.91"/>
    <point x="283.61" y="23.81" pressure="0.91"/>
  </stroke>
  <stroke id="1153" atlas="0" sx="1995" sy="149" w="18" h="16" x="234" y="140" layer="0" colour="#75716F" size="10.76">
    <point x="241.5" y="147.5" pressure="0.91"/>
    <point x="244.19" y="147.54" pressure="0.91"/>
  </stroke>
  <stroke id="1154" atlas="0" sx="36" sy="131" w="17" h="17" x="110" y="187" layer="0" colour="#CA543A" size="10.76">
    <point x="119.5" y="196.5" pressure="0.91"/>
    <point x="117.63" y="194.56" pressure="0.91"/>
  </stroke>
  <stroke id="1155" atlas="0" sx="1565" sy="166" w="11" h="12" x="292" y="37" layer="1" colour="#D4D1D2" size="5.38">
    <point x="297.5" y="43.5" pressure="0.91"/>
    <point x="296.89" y="42.3" pressure="0.91"/>
  </stroke>
  <stroke id="1156" atlas="0" sx="1577" sy="166" w="11" h="12" x="16" y="85" layer="1" colour="#7C0B2A" size="5.38">
    <point x="21.5" y="91.5" pressure="0.91"/>
    <point x="21.31" y="90.17" pressure="0.91"/>
  </stroke>
  <stroke id="1157" atlas="0" sx="1589" sy="166" w="11" h="12" x="251" y="99" layer="1" colour="#2C2B27" size="5.38">
    <point x="256.5" y="105.5" pressure="0.91"/>
    <point x="256.53" y="104.16" pressure="0.91"/>
  </stroke>
  <stroke id="1158" atlas="0" sx="1699" sy="196" w="11" h="7" x="218" y="233" layer="1" colour="#000000" size="5.38">
    <point x="223.5" y="239.5" pressure="0.91"/>
    <point x="223.72" y="238.17" pressure="0.91"/>
  </stroke>
  <stroke id="1159" atlas="0" sx="1601" sy="166" w="11" h="12" x="126" y="138" layer="1" colour="#000000" size="5.38">
    <point x="131.5" y="144.5" pressure="0.91"/>
    <point x="131.76" y="143.18" pressure="0.91"/>
  </stroke>
  <stroke id="1160" atlas="0" sx="1711" sy="196" w="11" h="7" x="150" y="0" layer="1" colour="#B9B4B4" size="5.38">
    <point x="155.5" y="0.5" pressure="0.91"/>
    <point x="155.44" y="1.84" pressure="0.91"/>
  </stroke>
  <stroke id="1161" atlas="0" sx="1201" sy="196" w="6" h="11" x="0" y="187" layer="1" colour="#DFC4CA" size="5.38">
    <point x="0.5" y="192.5" pressure="0.91"/>
    <point x="0.0" y="192.0" pressure="0.91"/>
  </stroke>
  <stroke id="1162" atlas="0" sx="1613" sy="166" w="11" h="12" x="88" y="72" layer="1" colour="#AEA7A4" size="5.38">
    <point x="93.5" y="77.5" pressure="0.91"/>
    <point x="92.86" y="78.68" pressure="0.91"/>
  </stroke>
  <stroke id="1163" atlas="0" sx="1625" sy="166" w="11" h="12" x="47" y="40" layer="1" colour="#A59C92" size="5.38">
    <point x="52.5" y="46.5" pressure="0.91"/>
    <point x="52.69" y="45.17" pressure="0.91"/>
  </stroke>
  <stroke id="1164" atlas="0" sx="1626" sy="183" w="12" h="11" x="120" y="76" layer="1" colour="#AE9371" size="5.38">
    <point x="125.5" y="81.5" pressure="0.91"/>
    <point x="126.74" y="80.98" pressure="0.91"/>
  </stroke>
  <stroke id="1165" atlas="0" sx="1639" sy="183" w="12" h="11" x="215" y="156" layer="1" colour="#BFB9BC" size="5.38">
    <point x="220.5" y="161.5" pressure="0.91"/>
    <point x="221.64" y="160.79" pressure="0.91"/>
  </stroke>
  <stroke id="1166" atlas="0" sx="1652" sy="183" w="12" h="11" x="52" y="74" layer="1" colour="#C5BDB3" size="5.38">
    <point x="58.5" y="79.5" pressure="0.91"/>
    <point x="57.18" y="79.74" pressure="0.91"/>
  </stroke>
  <stroke id="1167" atlas="0" sx="1665" sy="183" w="12" h="11" x="241" y="49" layer="1" colour="#7D7C7E" size="5.38">
    <point x="247.5" y="54.5" pressure="0.91"/>
    <point x="246.23" y="54.06" pressure="0.91"/>
  </stroke>
  <stroke id="1168" atlas="0" sx="1161" sy="196" w="7" h="11" x="0" y="107" layer="1" colour="#D4CAD1" size="5.38">
    <point x="0.5" y="112.5" pressure="0.91"/>
    <point x="1.8" y="112.16" pressure="0.91"/>
  </stroke>
  <stroke id="1169" atlas="0" sx="1678" sy="183" w="12" h="11" x="53" y="70" layer="1" colour="#D6C8C3" size="5.38">
    <point x="59.5" y="75.5" pressure="0.91"/>
    <point x="58.17" y="75.3" pressure="0.91"/>
  </stroke>
  <stroke id="1170" atlas="0" sx="1637" sy="166" w="11" h="12" x="13" y="94" layer="1" colour="#841019" size="5.38">
    <point x="18.5" y="100.5" pressure="0.91"/>
    <point x="17.97" y="99.27" pressure="0.91"/>
  </stroke>
  <stroke id="1171" atlas="0" sx="1884" sy="196" w="11" h="6" x="225" y="0" layer="1" colour="#DBCDCD" size="5.38">
    <point x="230.5" y="0.5" pressure="0.91"/>
    <point x="230.39" y="0.0" pressure="0.91"/>
  </stroke>
  <stroke id="1172" atlas="0" sx="1691" sy="183" w="12" h="11" x="276" y="125" layer="1" colour="#595753" size="5.38">
    <point x="282.5" y="130.5" pressure="0.91"/>
    <point x="281.17" y="130.31" pressure="0.91"/>
  </stroke>
  <stroke id="1173" atlas="0" sx="1649" sy="166" w="11" h="12" x="294" y="42" layer="1" colour="#BBB9BB" size="5.38">
    <point x="299.5" y="48.5" pressure="0.91"/>
    <point x="299.13" y="47.21" pressure="0.91"/>
  </stroke>
  <stroke id="1174" atlas="0" sx="1819" sy="196" w="12" h="6" x="126" y="0" layer="1" colour="#B0A7A5" size="5.38">
    <point x="131.5" y="0.5" pressure="0.91"/>
    <point x="132.76" y="0.03" pressure="0.91"/>
  </stroke>
  <stroke id="1175" atlas="0" sx="1704" sy="183" w="12" h="11" x="129" y="97" layer="1" colour="#D5B6A7" size="5.38">
    <point x="135.5" y="102.5" pressure="0.91"/>
    <point x="134.26" y="101.98" pressure="0.91"/>
  </stroke>
  <stroke id="1176" atlas="0" sx="1661" sy="166" w="11" h="12" x="105" y="110" layer="1" colour="#231517" size="5.38">
    <point x="110.5" y="115.5" pressure="0.91"/>
    <point x="109.59" y="116.49" pressure="0.91"/>
  </stroke>
  <stroke id="1177" atlas="0" sx="1717" sy="183" w="12" h="11" x="203" y="111" layer="1" colour="#FEF5F6" size="5.38">
    <point x="209.5" y="116.5" pressure="0.91"/>
    <point x="208.51" y="115.59" pressure="0.91"/>
  </stroke>
  <stroke id="1178" atlas="0" sx="1673" sy="166" w="11" h="12" x="226" y="173" layer="1" colour="#776E59" size="5.38">
    <point x="231.5" y="179.5" pressure="0.91"/>
    <point x="230.94" y="178.28" pressure="0.91"/>
  </stroke>
  <stroke id="1179" atlas="0" sx="1730" sy="183" w="12" h="11" x="98" y="51" layer="1" colour="#3C2C12" size="5.38">
    <point x="103.5" y="56.5" pressure="0.91"/>
    <point x="104.82" y="56.75" pressure="0.91"/>
  </stroke>
  <stroke id="1180" atlas="0" sx="1743" sy="183" w="12" h="11" x="286" y="136" layer="1" colour="#BEB4AD" size="5.38">
    <point x="291.5" y="141.5" pressure="0.91"/>
    <point x="292.66" y="140.81" pressure="0.91"/>
  </stroke>
  <stroke id="1181" atlas="0" sx="1756" sy="183" w="12" h="11" x="209" y="218" layer="1" colour="#5E200B" size="5.38">
    <point x="214.5" y="223.5" pressure="0.91"/>
    <point x="215.83" y="223.32" pressure="0.91"/>
  </stroke>
  <stroke id="1182" atlas="0" sx="1769" sy="183" w="12" h="11" x="308" y="108" layer="1" colour="#A09C94" size="5.38">
    <point x="313.5" y="113.5" pressure="0.91"/>
    <point x="314.82" y="113.26" pressure="0.91"/>
  </stroke>
  <stroke id="1183" atlas="0" sx="1782" sy="183" w="12" h="11" x="12" y="210" layer="1" colour="#DC9FA9" size="5.38">
    <point x="18.5" y="215.5" pressure="0.91"/>
    <point x="17.17" y="215.31" pressure="0.91"/>
  </stroke>
  <stroke id="1184" atlas="0" sx="1685" sy="166" w="11" h="12" x="41" y="104" layer="1" colour="#901017" size="5.38">
    <point x="46.5" y="110.5" pressure="0.91"/>
    <point x="46.41" y="109.16" pressure="0.91"/>
  </stroke>
  <stroke id="1185" atlas="0" sx="1697" sy="166" w="11" h="12" x="280" y="156" layer="1" colour="#484441" size="5.38">
    <point x="285.5" y="161.5" pressure="0.91"/>
    <point x="286.08" y="162.71" pressure="0.91"/>
  </stroke>
  <stroke id="1186" atlas="0" sx="1795" sy="183" w="12" h="11" x="239" y="221" layer="1" colour="#FEFDFD" size="5.38">
    <point x="245.5" y="226.5" pressure="0.91"/>
    <point x="244.16" y="226.49" pressure="0.91"/>
  </stroke>
  <stroke id="1187" atlas="0" sx="1709" sy="166" w="11" h="12" x="103" y="40" layer="1" colour="#B3A566" size="5.38">
    <point x="108.5" y="46.5" pressure="0.91"/>
    <point x="108.36" y="45.16" pressure="0.91"/>
  </stroke>
  <stroke id="1188" atlas="0" sx="1808" sy="183" w="12" h="11" x="142" y="185" layer="1" colour="#E4D1C9" size="5.38">
    <point x="147.5" y="190.5" pressure="0.91"/>
    <point x="148.78" y="190.1" pressure="0.91"/>
  </stroke>
  <stroke id="1189" atlas="0" sx="1721" sy="166" w="11" h="12" x="18" y="173" layer="1" colour="#600C11" size="5.38">
    <point x="23.5" y="178.5" pressure="0.91"/>
    <point x="23.18" y="179.81" pressure="0.91"/>
  </stroke>
  <stroke id="1190" atlas="0" sx="1733" sy="166" w="11" h="12" x="45" y="159" layer="1" colour="#C34E34" size="5.38">
    <point x="50.5" y="164.5" pressure="0.91"/>
    <point x="49.8" y="165.65" pressure="0.91"/>
  </stroke>
  <stroke id="1191" atlas="0" sx="1513" sy="166" w="12" h="12" x="227" y="169" layer="1" colour="#49312A" size="5.38">
    <point x="232.5" y="175.5" pressure="0.91"/>
    <point x="233.44" y="174.54" pressure="0.91"/>
  </stroke>
  <stroke id="1192" atlas="0" sx="1745" sy="166" w="11" h="12" x="278" y="159" layer="1" colour="#3B3833" size="5.38">
    <point x="283.5" y="164.5" pressure="0.91"/>
    <point x="283.92" y="165.78" pressure="0.91"/>
  </stroke>
  <stroke id="1193" atlas="0" sx="1821" sy="183" w="12" h="11" x="94" y="18" layer="1" colour="#F2ECE4" size="5.38">
    <point x="99.5" y="23.5" pressure="0.91"/>
    <point x="100.47" y="22.57" pressure="0.91"/>
  </stroke>
  <stroke id="1194" atlas="0" sx="1757" sy="166" w="11" h="12" x="248" y="93" layer="1" colour="#63625D" size="5.38">
    <point x="253.5" y="99.5" pressure="0.91"/>
    <point x="253.48" y="98.16" pressure="0.91"/>
  </stroke>
  <stroke id="1195" atlas="0" sx="1769" sy="166" w="11" h="12" x="224" y="149" layer="1" colour="#CEC6C4" size="5.38">
    <point x="229.5" y="155.5" pressure="0.91"/>
    <point x="229.98" y="154.24" pressure="0.91"/>
  </stroke>
  <stroke id="1196" atlas="0" sx="1834" sy="183" w="12" h="11" x="308" y="158" layer="1" colour="#9A8E8E" size="5.38">
    <point x="313.5" y="163.5" pressure="0.91"/>
    <point x="314.7" y="162.89" pressure="0.91"/>
  </stroke>
  <stroke id="1197" atlas="0" sx="1358" sy="196" w="12" h="10" x="9" y="230" layer="1" colour="#D5AC93" size="5.38">
    <point x="14.5" y="235.5" pressure="0.91"/>
    <point x="15.77" y="235.94" pressure="0.91"/>
  </stroke>
  <stroke id="1198" atlas="0" sx="1781" sy="166" w="11" h="12" x="294" y="52" layer="1" colour="#A7A4A6" size="5.38">
    <point x="299.5" y="58.5" pressure="0.91"/>
    <point x="298.59" y="57.51" pressure="0.91"/>
  </stroke>
  <stroke id="1199" atlas="0" sx="1847" sy="183" w="12" h="11" x="152" y="218" layer="1" colour="#CCB7B0" size="5.38">
    <point x="157.5" y="223.5" pressure="0.91"/>
    <point x="158.84" y="223.56" pressure="0.91"/>
  </stroke>
  <stroke id="1200" atlas="0" sx="1793" sy="166" w="11" h="12" x="13" y="226" layer="1" colour="#EEAA92" size="5.38">
    <point x="18.5" y="232.5" pressure="0.91"/>
    <point x="19.19" y="231.34" pressure="0.91"/>
  </stroke>
  <stroke id="1201" atlas="0" sx="1532" sy="196" w="12" h="9" x="36" y="0" layer="1" colour="#A8A6A7" size="5.38">
    <point x="42.5" y="3.5" pressure="0.91"/>
    <point x="41.25" y="3.99" pressure="0.91"/>
  </stroke>
  <stroke id="1202" atlas="0" sx="1692" sy="196" w="6" h="8" x="0" y="0" layer="1" colour="#B9B4B6" size="5.38">
    <point x="0.5" y="2.5" pressure="0.91"/>
    <point x="0.0" y="2.38" pressure="0.91"/>
  </stroke>
  <stroke id="1203" atlas="0" sx="1860" sy="183" w="12" h="11" x="222" y="138" layer="1" colour="#C4BFC4" size="5.38">
    <point x="228.5" y="143.5" pressure="0.91"/>
    <point x="227.28" y="142.94" pressure="0.91"/>
  </stroke>
  <stroke id="1204" atlas="0" sx="1873" sy="183" w="12" h="11" x="302" y="7" layer="1" colour="#8F8282" size="5.38">
    <point x="308.5" y="12.5" pressure="0.91"/>
    <point x="307.4" y="11.73" pressure="0.91"/>
  </stroke>
  <stroke id="1205" atlas="0" sx="1723" sy="196" w="11" h="7" x="38" y="0" layer="1" colour="#8C8A8B" size="5.38">
    <point x="43.5" y="0.5" pressure="0.91"/>
    <point x="43.18" y="1.81" pressure="0.91"/>
  </stroke>
  <stroke id="1206" atlas="0" sx="1805" sy="166" w="11" h="12" x="43" y="65" layer="1" colour="#949086" size="5.38">
    <point x="48.5" y="70.5" pressure="0.91"/>
    <point x="48.12" y="71.79" pressure="0.91"/>
  </stroke>
  <stroke id="1207" atlas="0" sx="1886" sy="183" w="12" h="11" x="176" y="149" layer="1" colour="#8E8387" size="5.38">
    <point x="181.5" y="154.5" pressure="0.91"/>
    <point x="182.56" y="155.32" pressure="0.91"/>
  </stroke>
  <stroke id="1208" atlas="0" sx="1899" sy="183" w="12" h="11" x="193" y="134" layer="1" colour="#E3D9D9" size="5.38">
    <point x="198.5" y="139.5" pressure="0.91"/>
    <point x="199.84" y="139.54" pressure="0.91"/>
  </stroke>
  <stroke id="1209" atlas="0" sx="1912" sy="183" w="12" h="11" x="249" y="202" layer="1" colour="#242424" size="5.38">
    <point x="255.5" y="207.5" pressure="0.91"/>
    <point x="254.16" y="207.44" pressure="0.91"/>
  </stroke>
  <stroke id="1210" atlas="0" sx="1130" sy="196" w="10" h="11" x="310" y="144" layer="1" colour="#ADA59C" size="5.38">
    <point x="315.5" y="149.5" pressure="0.91"/>
    <point x="316.59" y="148.71" pressure="0.91"/>
  </stroke>
  <stroke id="1211" atlas="0" sx="1925" sy="183" w="12" h="11" x="304" y="203" layer="1" colour="#000000" size="5.38">
    <point x="309.5" y="208.5" pressure="0.91"/>
    <point x="310.85" y="208.5" pressure="0.91"/>
  </stroke>
  <stroke id="1212" atlas="0" sx="1817" sy="166" w="11" h="12" x="136" y="66" layer="1" colour="#B78A80" size="5.38">
    <point x="141.5" y="72.5" pressure="0.91"/>
    <point x="141.57" y="71.16" pressure="0.91"/>
  </stroke>
  <stroke id="1213" atlas="0" sx="1938" sy="183" w="12" h="11" x="247" y="184" layer="1" colour="#000000" size="5.38">
    <point x="252.5" y="189.5" pressure="0.91"/>
    <point x="253.84" y="189.41" pressure="0.91"/>
  </stroke>
  <stroke id="1214" atlas="0" sx="1118" sy="196" w="11" h="11" x="309" y="136" layer="1" colour="#8B847F" size="5.38">
    <point x="314.5" y="141.5" pressure="0.91"/>
    <point x="315.52" y="140.62" pressure="0.91"/>
  </stroke>
  <stroke id="1215" atlas="0" sx="1951" sy="183" w="12" h="11" x="134" y="80" layer="1" colour="#B69284" size="5.38">
    <point x="140.5" y="85.5" pressure="0.91"/>
    <point x="139.37" y="84.77" pressure="0.91"/>
  </stroke>
  <stroke id="1216" atlas="0" sx="1829" sy="166" w="11" h="12" x="199" y="194" layer="1" colour="#D9774A" size="5.38">
    <point x="204.5" y="199.5" pressure="0.91"/>
    <point x="204.05" y="200.77" pressure="0.91"/>
  </stroke>
  <stroke id="1217" atlas="0" sx="1841" sy="166" w="11" h="12" x="2" y="106" layer="1" colour="#E8DBDF" size="5.38">
    <point x="7.5" y="112.5" pressure="0.91"/>
    <point x="7.53" y="111.16" pressure="0.91"/>
  </stroke>
  <stroke id="1218" atlas="0" sx="1964" sy="183" w="12" h="11" x="188" y="144" layer="1" colour="#C87074" size="5.38">
    <point x="193.5" y="149.5" pressure="0.91"/>
    <point x="194.56" y="150.33" pressure="0.91"/>
  </stroke>
  <stroke id="1219" atlas="0" sx="1853" sy="166" w="11" h="12" x="263" y="119" layer="1" colour="#CBCAD2" size="5.38">
    <point x="268.5" y="125.5" pressure="0.91"/>
    <point x="268.67" y="124.17" pressure="0.91"/>
  </stroke>
  <stroke id="1220" atlas="0" sx="1832" sy="196" w="12" h="6" x="165" y="0" layer="1" colour="#DDD2D5" size="5.38">
    <point x="170.5" y="0.5" pressure="0.91"/>
    <point x="171.72" y="0.0" pressure="0.91"/>
  </stroke>
  <stroke id="1221" atlas="0" sx="1865" sy="166" w="11" h="12" x="274" y="126" layer="1" colour="#B9B9C0" size="5.38">
    <point x="279.5" y="132.5" pressure="0.91"/>
    <point x="278.76" y="131.38" pressure="0.91"/>
  </stroke>
  <stroke id="1222" atlas="0" sx="1877" sy="166" w="11" h="12" x="170" y="154" layer="1" colour="#453F3B" size="5.38">
    <point x="175.5" y="160.5" pressure="0.91"/>
    <point x="176.39" y="159.5" pressure="0.91"/>
  </stroke>
  <stroke id="1223" atlas="0" sx="1977" sy="183" w="12" h="11" x="307" y="186" layer="1" colour="#131313" size="5.38">
    <point x="312.5" y="191.5" pressure="0.91"/>
    <point x="313.85" y="191.5" pressure="0.91"/>
  </stroke>
  <stroke id="1224" atlas="0" sx="1990" sy="183" w="12" h="11" x="98" y="63" layer="1" colour="#372C10" size="5.38">
    <point x="104.5" y="68.5" pressure="0.91"/>
    <point x="103.51" y="67.59" pressure="0.91"/>
  </stroke>
  <stroke id="1225" atlas="0" sx="2003" sy="183" w="12" h="11" x="195" y="79" layer="1" colour="#B9B0A8" size="5.38">
    <point x="200.5" y="84.5" pressure="0.91"/>
    <point x="201.5" y="85.4" pressure="0.91"/>
  </stroke>
  <stroke id="1226" atlas="0" sx="1896" sy="196" w="11" h="6" x="263" y="234" layer="1" colour="#23150C" size="5.38">
    <point x="268.5" y="239.5" pressure="0.91"/>
    <point x="269.19" y="239.99" pressure="0.91"/>
  </stroke>
  <stroke id="1227" atlas="0" sx="2016" sy="183" w="12" h="11" x="186" y="38" layer="1" colour="#D2C8C6" size="5.38">
    <point x="191.5" y="43.5" pressure="0.91"/>
    <point x="192.78" y="43.93" pressure="0.91"/>
  </stroke>
  <stroke id="1228" atlas="0" sx="1889" sy="166" w="11" h="12" x="214" y="169" layer="1" colour="#B7AAA1" size="5.38">
    <point x="219.5" y="174.5" pressure="0.91"/>
    <point x="219.98" y="175.76" pressure="0.91"/>
  </stroke>
  <stroke id="1229" atlas="0" sx="1901" sy="166" w="11" h="12" x="249" y="97" layer="1" colour="#5B5853" size="5.38">
    <point x="254.5" y="103.5" pressure="0.91"/>
    <point x="254.47" y="102.16" pressure="0.91"/>
  </stroke>
  <stroke id="1230" atlas="0" sx="2029" sy="183" w="12" h="11" x="303" y="185" layer="1" colour="#000000" size="5.38">
    <point x="308.5" y="190.5" pressure="0.91"/>
    <point x="309.85" y="190.5" pressure="0.91"/>
  </stroke>
  <stroke id="1231" atlas="0" sx="1913" sy="166" w="11" h="12" x="162" y="50" layer="1" colour="#190E06" size="5.38">
    <point x="167.5" y="56.5" pressure="0.91"/>
    <point x="166.73" y="55.39" pressure="0.91"/>
  </stroke>
  <stroke id="1232" atlas="0" sx="0" sy="196" w="12" h="11" x="79" y="195" layer="1" colour="#F63C41" size="5.38">
    <point x="85.5" y="200.5" pressure="0.91"/>
    <point x="84.27" y="199.96" pressure="0.91"/>
  </stroke>
  <stroke id="1233" atlas="0" sx="1735" sy="196" w="11" h="7" x="55" y="0" layer="1" colour="#919092" size="5.38">
    <point x="60.5" y="0.5" pressure="0.91"/>
    <point x="60.15" y="1.8" pressure="0.91"/>
  </stroke>
  <stroke id="1234" atlas="0" sx="13" sy="196" w="12" h="11" x="109" y="36" layer="1" colour="#90704E" size="5.38">
    <point x="114.5" y="41.5" pressure="0.91"/>
    <point x="115.82" y="41.75" pressure="0.91"/>
  </stroke>
  <stroke id="1235" atlas="0" sx="26" sy="196" w="12" h="11" x="167" y="140" layer="1" colour="#4E4746" size="5.38">
    <point x="173.5" y="145.5" pressure="0.91"/>
    <point x="172.24" y="145.02" pressure="0.91"/>
  </stroke>
  <stroke id="1236" atlas="0" sx="39" sy="196" w="12" h="11" x="287" y="17" layer="1" colour="#9A908E" size="5.38">
    <point x="293.5" y="22.5" pressure="0.91"/>
    <point x="292.31" y="21.87" pressure="0.91"/>
  </stroke>
  <stroke id="1237" atlas="0" sx="1925" sy="166" w="11" h="12" x="200" y="128" layer="1" colour="#DAD6D8" size="5.38">
    <point x="205.5" y="134.5" pressure="0.91"/>
    <point x="205.0" y="133.25" pressure="0.91"/>
  </stroke>
  <stroke id="1238" atlas="0" sx="52" sy="196" w="12" h="11" x="253" y="199" layer="1" colour="#000000" size="5.38">
    <point x="258.5" y="204.5" pressure="0.91"/>
    <point x="259.85" y="204.5" pressure="0.91"/>
  </stroke>
  <stroke id="1239" atlas="0" sx="1671" sy="196" w="11" h="8" x="205" y="0" layer="1" colour="#A8A2A2" size="5.38">
    <point x="210.5" y="1.5" pressure="0.91"/>
    <point x="209.93" y="2.72" pressure="0.91"/>
  </stroke>
  <stroke id="1240" atlas="0" sx="1937" sy="166" w="11" h="12" x="26" y="75" layer="1" colour="#AE6666" size="5.38">
    <point x="31.5" y="80.5" pressure="0.91"/>
    <point x="32.26" y="81.61" pressure="0.91"/>
  </stroke>
  <stroke id="1241" atlas="0" sx="1908" sy="196" w="11" h="6" x="260" y="234" layer="1" colour="#000000" size="5.38">
    <point x="265.5" y="239.5" pressure="0.91"/>
    <point x="266.41" y="239.99" pressure="0.91"/>
  </stroke>
  <stroke id="1242" atlas="0" sx="1949" sy="166" w="11" h="12" x="57" y="115" layer="1" colour="#D2CFD4" size="5.38">
    <point x="62.5" y="120.5" pressure="0.91"/>
    <point x="62.38" y="121.84" pressure="0.91"/>
  </stroke>
  <stroke id="1243" atlas="0" sx="65" sy="196" w="12" h="11" x="211" y="158" layer="1" colour="#C0B6B5" size="5.38">
    <point x="216.5" y="163.5" pressure="0.91"/>
    <point x="217.7" y="164.1" pressure="0.91"/>
  </stroke>
  <stroke id="1244" atlas="0" sx="78" sy="196" w="12" h="11" x="199" y="3" layer="1" colour="#D5C5C5" size="5.38">
    <point x="204.5" y="8.5" pressure="0.91"/>
    <point x="205.76" y="8.02" pressure="0.91"/>
  </stroke>
  <stroke id="1245" atlas="0" sx="91" sy="196" w="12" h="11" x="204" y="13" layer="1" colour="#D4C6C4" size="5.38">
    <point x="210.5" y="18.5" pressure="0.91"/>
    <point x="209.35" y="17.8" pressure="0.91"/>
  </stroke>
  <stroke id="1246" atlas="0" sx="1526" sy="166" w="12" h="12" x="209" y="88" layer="1" colour="#C0AEAC" size="5.38">
    <point x="214.5" y="93.5" pressure="0.91"/>
    <point x="215.44" y="94.46" pressure="0.91"/>
  </stroke>
  <stroke id="1247" atlas="0" sx="104" sy="196" w="12" h="11" x="144" y="149" layer="1" colour="#0C0B09" size="5.38">
    <point x="150.5" y="154.5" pressure="0.91"/>
    <point x="149.16" y="154.36" pressure="0.91"/>
  </stroke>
  <stroke id="1248" atlas="0" sx="117" sy="196" w="12" h="11" x="205" y="106" layer="1" colour="#DDD3D1" size="5.38">
    <point x="210.5" y="111.5" pressure="0.91"/>
    <point x="211.49" y="112.41" pressure="0.91"/>
  </stroke>
  <stroke id="1249" atlas="0" sx="1961" sy="166" w="11" h="12" x="66" y="132" layer="1" colour="#C6733F" size="5.38">
    <point x="71.5" y="138.5" pressure="0.91"/>
    <point x="71.0" y="137.25" pressure="0.91"/>
  </stroke>
  <stroke id="1250" atlas="0" sx="130" sy="196" w="12" h="11" x="134" y="161" layer="1" colour="#695F61" size="5.38">
    <point x="139.5" y="166.5" pressure="0.91"/>
    <point x="140.8" y="166.86" pressure="0.91"/>
  </stroke>
  <stroke id="1251" atlas="0" sx="143" sy="196" w="12" h="11" x="16" y="45" layer="1" colour="#13111B" size="5.38">
    <point x="21.5" y="50.5" pressure="0.91"/>
    <point x="22.74" y="51.01" pressure="0.91"/>
  </stroke>
  <stroke id="1252" atlas="0" sx="1973" sy="166" w="11" h="12" x="94" y="53" layer="1" colour="#5C4519" size="5.38">
    <point x="99.5" y="59.5" pressure="0.91"/>
    <point x="99.86" y="58.2" pressure="0.91"/>
  </stroke>
  <stroke id="1253" atlas="0" sx="156" sy="196" w="12" h="11" x="26" y="116" layer="1" colour="#720C2C" size="5.38">
    <point x="32.5" y="121.5" pressure="0.91"/>
    <point x="31.19" y="121.18" pressure="0.91"/>
  </stroke>
  <stroke id="1254" atlas="0" sx="1845" sy="196" w="12" h="6" x="235" y="234" layer="1" colour="#281B0A" size="5.38">
    <point x="240.5" y="239.5" pressure="0.91"/>
    <point x="241.82" y="239.26" pressure="0.91"/>
  </stroke>
  <stroke id="1255" atlas="0" sx="169" sy="196" w="12" h="11" x="86" y="13" layer="1" colour="#B6AAA7" size="5.38">
    <point x="92.5" y="18.5" pressure="0.91"/>
    <point x="91.3" y="19.12" pressure="0.91"/>
  </stroke>
  <stroke id="1256" atlas="0" sx="182" sy="196" w="12" h="11" x="263" y="222" layer="1" colour="#F1F2F1" size="5.38">
    <point x="268.5" y="227.5" pressure="0.91"/>
    <point x="269.68" y="228.14" pressure="0.91"/>
  </stroke>
  <stroke id="1257" atlas="0" sx="1985" sy="166" w="11" h="12" x="114" y="90" layer="1" colour="#AE977C" size="5.38">
    <point x="119.5" y="95.5" pressure="0.91"/>
    <point x="120.05" y="96.73" pressure="0.91"/>
  </stroke>
  <stroke id="1258" atlas="0" sx="1997" sy="166" w="11" h="12" x="75" y="93" layer="1" colour="#CAC5C5" size="5.38">
    <point x="80.5" y="98.5" pressure="0.91"/>
    <point x="79.57" y="99.47" pressure="0.91"/>
  </stroke>
  <stroke id="1259" atlas="0" sx="2009" sy="166" w="11" h="12" x="279" y="89" layer="1" colour="#918984" size="5.38">
    <point x="284.5" y="94.5" pressure="0.91"/>
    <point x="284.49" y="95.84" pressure="0.91"/>
  </stroke>
  <stroke id="1260" atlas="0" sx="1368" sy="183" w="10" h="12" x="0" y="105" layer="1" colour="#B5B0B8" size="5.38">
    <point x="4.5" y="111.5" pressure="0.91"/>
    <point x="4.51" y="110.16" pressure="0.91"/>
  </stroke>
  <stroke id="1261" atlas="0" sx="2021" sy="166" w="11" h="12" x="0" y="17" layer="1" colour="#3D2564" size="5.38">
    <point x="5.5" y="23.5" pressure="0.91"/>
    <point x="4.9" y="22.29" pressure="0.91"/>
  </stroke>
  <stroke id="1262" atlas="0" sx="2033" sy="166" w="11" h="12" x="264" y="43" layer="1" colour="#847432" size="5.38">
    <point x="269.5" y="48.5" pressure="0.91"/>
    <point x="269.52" y="49.84" pressure="0.91"/>
  </stroke>
  <stroke id="1263" atlas="0" sx="195" sy="196" w="12" h="11" x="140" y="104" layer="1" colour="#927959" size="5.38">
    <point x="145.5" y="109.5" pressure="0.91"/>
    <point x="146.71" y="108.9" pressure="0.91"/>
  </stroke>
  <stroke id="1264" atlas="0" sx="0" sy="183" w="11" h="12" x="150" y="122" layer="1" colour="#000000" size="5.38">
    <point x="155.5" y="128.5" pressure="0.91"/>
    <point x="155.59" y="127.16" pressure="0.91"/>
  </stroke>
  <stroke id="1265" atlas="0" sx="12" sy="183" w="11" h="12" x="259" y="10" layer="1" colour="#2F2501" size="5.38">
    <point x="264.5" y="16.5" pressure="0.91"/>
    <point x="264.4" y="15.16" pressure="0.91"/>
  </stroke>
  <stroke id="1266" atlas="0" sx="24" sy="183" w="11" h="12" x="170" y="214" layer="1" colour="#76535B" size="5.38">
    <point x="175.5" y="220.5" pressure="0.91"/>
    <point x="174.82" y="219.34" pressure="0.91"/>
  </stroke>
  <stroke id="1267" atlas="0" sx="36" sy="183" w="11" h="12" x="19" y="135" layer="1" colour="#D6BDBC" size="5.38">
    <point x="24.5" y="140.5" pressure="0.91"/>
    <point x="24.96" y="141.76" pressure="0.91"/>
  </stroke>
  <stroke id="1268" atlas="0" sx="208" sy="196" w="12" h="11" x="87" y="219" layer="1" colour="#7D4F8C" size="5.38">
    <point x="93.5" y="224.5" pressure="0.91"/>
    <point x="92.52" y="225.43" pressure="0.91"/>
  </stroke>
  <stroke id="1269" atlas="0" sx="48" sy="183" w="11" h="12" x="210" y="62" layer="1" colour="#DBC9C4" size="5.38">
    <point x="215.5" y="67.5" pressure="0.91"/>
    <point x="215.69" y="68.83" pressure="0.91"/>
  </stroke>
  <stroke id="1270" atlas="0" sx="1658" sy="196" w="12" h="8" x="240" y="0" layer="1" colour="#AC9D9B" size="5.38">
    <point x="246.5" y="2.5" pressure="0.91"/>
    <point x="245.44" y="1.67" pressure="0.91"/>
  </stroke>
  <stroke id="1271" atlas="0" sx="221" sy="196" w="12" h="11" x="201" y="53" layer="1" colour="#E7DDD4" size="5.38">
    <point x="206.5" y="58.5" pressure="0.91"/>
    <point x="207.84" y="58.65" pressure="0.91"/>
  </stroke>
  <stroke id="1272" atlas="0" sx="60" sy="183" w="11" h="12" x="29" y="29" layer="1" colour="#574956" size="5.38">
    <point x="34.5" y="34.5" pressure="0.91"/>
    <point x="34.88" y="35.79" pressure="0.91"/>
  </stroke>
  <stroke id="1273" atlas="0" sx="72" sy="183" w="11" h="12" x="172" y="212" layer="1" colour="#473146" size="5.38">
    <point x="177.5" y="218.5" pressure="0.91"/>
    <point x="177.55" y="217.16" pressure="0.91"/>
  </stroke>
  <stroke id="1274" atlas="0" sx="234" sy="196" w="12" h="11" x="156" y="197" layer="1" colour="#9F463C" size="5.38">
    <point x="161.5" y="202.5" pressure="0.91"/>
    <point x="162.69" y="203.13" pressure="0.91"/>
  </stroke>
  <stroke id="1275" atlas="0" sx="84" sy="183" w="11" h="12" x="28" y="129" layer="1" colour="#A87A7C" size="5.38">
    <point x="33.5" y="135.5" pressure="0.91"/>
    <point x="32.78" y="134.36" pressure="0.91"/>
  </stroke>
  <stroke id="1276" atlas="0" sx="247" sy="196" w="12" h="11" x="121" y="44" layer="1" colour="#AB7860" size="5.38">
    <point x="127.5" y="49.5" pressure="0.91"/>
    <point x="126.16" y="49.61" pressure="0.91"/>
  </stroke>
  <stroke id="1277" atlas="0" sx="96" sy="183" w="11" h="12" x="299" y="138" layer="1" colour="#8E8480" size="5.38">
    <point x="304.5" y="144.5" pressure="0.91"/>
    <point x="304.99" y="143.25" pressure="0.91"/>
  </stroke>
  <stroke id="1278" atlas="0" sx="1920" sy="196" w="11" h="6" x="98" y="0" layer="1" colour="#C4BDB8" size="5.38">
    <point x="103.5" y="0.5" pressure="0.91"/>
    <point x="103.01" y="0.0" pressure="0.91"/>
  </stroke>
  <stroke id="1279" atlas="0" sx="108" sy="183" w="11" h="12" x="21" y="98" layer="1" colour="#49070D" size="5.38">
    <point x="26.5" y="104.5" pressure="0.91"/>
    <point x="25.81" y="103.35" pressure="0.91"/>
  </stroke>
  <stroke id="1280" atlas="0" sx="120" sy="183" w="11" h="12" x="293" y="228" layer="1" colour="#1D1817" size="5.38">
    <point x="298.5" y="234.5" pressure="0.91"/>
    <point x="297.63" y="233.48" pressure="0.91"/>
  </stroke>
  <stroke id="1281" atlas="0" sx="132" sy="183" w="11" h="12" x="226" y="151" layer="1" colour="#8B8280" size="5.38">
    <point x="231.5" y="157.5" pressure="0.91"/>
    <point x="232.08" y="156.29" pressure="0.91"/>
  </stroke>
  <stroke id="1282" atlas="0" sx="1932" sy="196" w="11" h="6" x="162" y="0" layer="1" colour="#AFA6A7" size="5.38">
    <point x="167.5" y="0.5" pressure="0.91"/>
    <point x="167.94" y="0.0" pressure="0.91"/>
  </stroke>
  <stroke id="1283" atlas="0" sx="260" sy="196" w="12" h="11" x="302" y="92" layer="1" colour="#DAD7CF" size="5.38">
    <point x="308.5" y="97.5" pressure="0.91"/>
    <point x="307.3" y="96.9" pressure="0.91"/>
  </stroke>
  <stroke id="1284" atlas="0" sx="144" sy="183" w="11" h="12" x="276" y="35" layer="1" colour="#7D7978" size="5.38">
    <point x="281.5" y="41.5" pressure="0.91"/>
    <point x="281.51" y="40.16" pressure="0.91"/>
  </stroke>
  <stroke id="1285" atlas="0" sx="273" sy="196" w="12" h="11" x="107" y="228" layer="1" colour="#B9B0C0" size="5.38">
    <point x="113.5" y="233.5" pressure="0.91"/>
    <point x="112.41" y="232.71" pressure="0.91"/>
  </stroke>
  <stroke id="1286" atlas="0" sx="156" sy="183" w="11" h="12" x="3" y="58" layer="1" colour="#381B60" size="5.38">
    <point x="8.5" y="63.5" pressure="0.91"/>
    <point x="8.69" y="64.83" pressure="0.91"/>
  </stroke>
  <stroke id="1287" atlas="0" sx="1539" sy="166" w="12" h="12" x="284" y="16" layer="1" colour="#B5A9A7" size="5.38">
    <point x="289.5" y="22.5" pressure="0.91"/>
    <point x="290.46" y="21.56" pressure="0.91"/>
  </stroke>
  <stroke id="1288" atlas="0" sx="286" sy="196" w="12" h="11" x="266" y="225" layer="1" colour="#C4C2BF" size="5.38">
    <point x="271.5" y="230.5" pressure="0.91"/>
    <point x="272.66" y="231.18" pressure="0.91"/>
  </stroke>
  <stroke id="1289" atlas="0" sx="299" sy="196" w="12" h="11" x="299" y="109" layer="1" colour="#9E9590" size="5.38">
    <point x="304.5" y="114.5" pressure="0.91"/>
    <point x="305.84" y="114.53" pressure="0.91"/>
  </stroke>
  <stroke id="1290" atlas="0" sx="168" sy="183" w="11" h="12" x="8" y="30" layer="1" colour="#100C3A" size="5.38">
    <point x="13.5" y="36.5" pressure="0.91"/>
    <point x="13.23" y="35.18" pressure="0.91"/>
  </stroke>
  <stroke id="1291" atlas="0" sx="180" sy="183" w="11" h="12" x="53" y="178" layer="1" colour="#EBA359" size="5.38">
    <point x="58.5" y="183.5" pressure="0.91"/>
    <point x="59.24" y="184.62" pressure="0.91"/>
  </stroke>
  <stroke id="1292" atlas="0" sx="312" sy="196" w="12" h="11" x="274" y="185" layer="1" colour="#000000" size="5.38">
    <point x="279.5" y="190.5" pressure="0.91"/>
    <point x="280.85" y="190.5" pressure="0.91"/>
  </stroke>
  <stroke id="1293" atlas="0" sx="192" sy="183" w="11" h="12" x="302" y="154" layer="1" colour="#99918D" size="5.38">
    <point x="307.5" y="160.5" pressure="0.91"/>
    <point x="308.13" y="159.31" pressure="0.91"/>
  </stroke>
  <stroke id="1294" atlas="0" sx="204" sy="183" w="11" h="12" x="46" y="114" layer="1" colour="#4C100A" size="5.38">
    <point x="51.5" y="119.5" pressure="0.91"/>
    <point x="51.75" y="120.82" pressure="0.91"/>
  </stroke>
  <stroke id="1295" atlas="0" sx="325" sy="196" w="12" h="11" x="140" y="137" layer="1" colour="#000000" size="5.38">
    <point x="145.5" y="142.5" pressure="0.91"/>
    <point x="146.72" y="141.94" pressure="0.91"/>
  </stroke>
  <stroke id="1296" atlas="0" sx="1858" sy="196" w="12" h="6" x="237" y="0" layer="1" colour="#C7B5B4" size="5.38">
    <point x="243.5" y="0.5" pressure="0.91"/>
    <point x="242.36" y="0.0" pressure="0.91"/>
  </stroke>
  <stroke id="1297" atlas="0" sx="1747" sy="196" w="11" h="7" x="56" y="233" layer="1" colour="#B85824" size="5.38">
    <point x="61.5" y="239.5" pressure="0.91"/>
    <point x="61.39" y="238.16" pressure="0.91"/>
  </stroke>
  <stroke id="1298" atlas="0" sx="338" sy="196" w="12" h="11" x="223" y="70" layer="1" colour="#BCB0AB" size="5.38">
    <point x="229.5" y="75.5" pressure="0.91"/>
    <point x="228.19" y="75.22" pressure="0.91"/>
  </stroke>
  <stroke id="1299" atlas="0" sx="216" sy="183" w="11" h="12" x="161" y="21" layer="1" colour="#765A30" size="5.38">
    <point x="166.5" y="27.5" pressure="0.91"/>
    <point x="167.04" y="26.27" pressure="0.91"/>
  </stroke>
  <stroke id="1300" atlas="0" sx="228" sy="183" w="11" h="12" x="174" y="94" layer="1" colour="#E6DDDC" size="5.38">
    <point x="179.5" y="100.5" pressure="0.91"/>
    <point x="180.35" y="99.45" pressure="0.91"/>
  </stroke>
  <stroke id="1301" atlas="0" sx="240" sy="183" w="11" h="12" x="96" y="1" layer="1" colour="#A7A19D" size="5.38">
    <point x="101.5" y="6.5" pressure="0.91"/>
    <point x="100.96" y="7.73" pressure="0.91"/>
  </stroke>
  <stroke id="1302" atlas="0" sx="351" sy="196" w="12" h="11" x="97" y="83" layer="1" colour="#EBE7E8" size="5.38">
    <point x="103.5" y="88.5" pressure="0.91"/>
    <point x="102.17" y="88.67" pressure="0.91"/>
  </stroke>
  <stroke id="1303" atlas="0" sx="364" sy="196" w="12" h="11" x="159" y="45" layer="1" colour="#221506" size="5.38">
    <point x="164.5" y="50.5" pressure="0.91"/>
    <point x="165.84" y="50.54" pressure="0.91"/>
  </stroke>
  <stroke id="1304" atlas="0" sx="252" sy="183" w="11" h="12" x="6" y="70" layer="1" colour="#2D1B5D" size="5.38">
    <point x="11.5" y="75.5" pressure="0.91"/>
    <point x="11.81" y="76.81" pressure="0.91"/>
  </stroke>
  <stroke id="1305" atlas="0" sx="377" sy="196" w="12" h="11" x="165" y="104" layer="1" colour="#F7EDEA" size="5.38">
    <point x="171.5" y="109.5" pressure="0.91"/>
    <point x="170.49" y="108.62" pressure="0.91"/>
  </stroke>
  <stroke id="1306" atlas="0" sx="390" sy="196" w="12" h="11" x="74" y="36" layer="1" colour="#ADA197" size="5.38">
    <point x="79.5" y="41.5" pressure="0.91"/>
    <point x="80.64" y="40.79" pressure="0.91"/>
  </stroke>
  <stroke id="1307" atlas="0" sx="264" sy="183" w="11" h="12" x="41" y="29" layer="1" colour="#A8A395" size="5.38">
    <point x="46.5" y="35.5" pressure="0.91"/>
    <point x="46.46" y="34.16" pressure="0.91"/>
  </stroke>
  <stroke id="1308" atlas="0" sx="276" sy="183" w="11" h="12" x="223" y="142" layer="1" colour="#F8F1F4" size="5.38">
    <point x="228.5" y="148.5" pressure="0.91"/>
    <point x="229.35" y="147.46" pressure="0.91"/>
  </stroke>
  <stroke id="1309" atlas="0" sx="403" sy="196" w="12" h="11" x="124" y="137" layer="1" colour="#110D08" size="5.38">
    <point x="129.5" y="142.5" pressure="0.91"/>
    <point x="130.49" y="141.59" pressure="0.91"/>
  </stroke>
  <stroke id="1310" atlas="0" sx="416" sy="196" w="12" h="11" x="130" y="105" layer="1" colour="#87645A" size="5.38">
    <point x="135.5" y="110.5" pressure="0.91"/>
    <point x="136.84" y="110.44" pressure="0.91"/>
  </stroke>
  <stroke id="1311" atlas="0" sx="429" sy="196" w="12" h="11" x="28" y="220" layer="1" colour="#D54844" size="5.38">
    <point x="34.5" y="225.5" pressure="0.91"/>
    <point x="33.16" y="225.42" pressure="0.91"/>
  </stroke>
  <stroke id="1312" atlas="0" sx="442" sy="196" w="12" h="11" x="290" y="164" layer="1" colour="#8B8180" size="5.38">
    <point x="295.5" y="169.5" pressure="0.91"/>
    <point x="296.83" y="169.27" pressure="0.91"/>
  </stroke>
  <stroke id="1313" atlas="0" sx="288" sy="183" w="11" h="12" x="147" y="136" layer="1" colour="#070707" size="5.38">
    <point x="152.5" y="142.5" pressure="0.91"/>
    <point x="152.09" y="141.22" pressure="0.91"/>
  </stroke>
  <stroke id="1314" atlas="0" sx="1759" sy="196" w="11" h="7" x="157" y="233" layer="1" colour="#EBDBBF" size="5.38">
    <point x="162.5" y="238.5" pressure="0.91"/>
    <point x="162.6" y="239.84" pressure="0.91"/>
  </stroke>
  <stroke id="1315" atlas="0" sx="300" sy="183" w="11" h="12" x="250" y="80" layer="1" colour="#494642" size="5.38">
    <point x="255.5" y="86.5" pressure="0.91"/>
    <point x="255.53" y="85.16" pressure="0.91"/>
  </stroke>
  <stroke id="1316" atlas="0" sx="1379" sy="183" w="7" h="12" x="313" y="59" layer="1" colour="#C3C0C3" size="5.38">
    <point x="318.5" y="65.5" pressure="0.91"/>
    <point x="318.08" y="64.22" pressure="0.91"/>
  </stroke>
  <stroke id="1317" atlas="0" sx="455" sy="196" w="12" h="11" x="143" y="57" layer="1" colour="#A8976C" size="5.38">
    <point x="148.5" y="62.5" pressure="0.91"/>
    <point x="149.71" y="61.91" pressure="0.91"/>
  </stroke>
  <stroke id="1318" atlas="0" sx="1395" sy="183" w="6" h="12" x="0" y="152" layer="1" colour="#570A28" size="5.38">
    <point x="0.5" y="157.5" pressure="0.91"/>
    <point x="0.46" y="158.84" pressure="0.91"/>
  </stroke>
  <stroke id="1319" atlas="0" sx="312" sy="183" w="11" h="12" x="250" y="162" layer="1" colour="#A89996" size="5.38">
    <point x="255.5" y="167.5" pressure="0.91"/>
    <point x="255.89" y="168.79" pressure="0.91"/>
  </stroke>
  <stroke id="1320" atlas="0" sx="468" sy="196" w="12" h="11" x="145" y="200" layer="1" colour="#734024" size="5.38">
    <point x="150.5" y="205.5" pressure="0.91"/>
    <point x="151.77" y="205.96" pressure="0.91"/>
  </stroke>
  <stroke id="1321" atlas="0" sx="481" sy="196" w="12" h="11" x="124" y="76" layer="1" colour="#DFBE9B" size="5.38">
    <point x="130.5" y="81.5" pressure="0.91"/>
    <point x="129.29" y="82.09" pressure="0.91"/>
  </stroke>
  <stroke id="1322" atlas="0" sx="494" sy="196" w="12" h="11" x="181" y="22" layer="1" colour="#B4AFAB" size="5.38">
    <point x="187.5" y="27.5" pressure="0.91"/>
    <point x="186.38" y="26.75" pressure="0.91"/>
  </stroke>
  <stroke id="1323" atlas="0" sx="324" sy="183" w="11" h="12" x="22" y="101" layer="1" colour="#640920" size="5.38">
    <point x="27.5" y="107.5" pressure="0.91"/>
    <point x="27.32" y="106.17" pressure="0.91"/>
  </stroke>
  <stroke id="1324" atlas="0" sx="336" sy="183" w="11" h="12" x="287" y="88" layer="1" colour="#D4D2C7" size="5.38">
    <point x="292.5" y="94.5" pressure="0.91"/>
    <point x="291.92" y="93.28" pressure="0.91"/>
  </stroke>
  <stroke id="1325" atlas="0" sx="507" sy="196" w="12" h="11" x="119" y="46" layer="1" colour="#D5B292" size="5.38">
    <point x="125.5" y="51.5" pressure="0.91"/>
    <point x="124.19" y="51.2" pressure="0.91"/>
  </stroke>
  <stroke id="1326" atlas="0" sx="520" sy="196" w="12" h="11" x="274" y="228" layer="1" colour="#EFEFEE" size="5.38">
    <point x="279.5" y="233.5" pressure="0.91"/>
    <point x="280.6" y="234.28" pressure="0.91"/>
  </stroke>
  <stroke id="1327" atlas="0" sx="348" sy="183" w="11" h="12" x="44" y="106" layer="1" colour="#943D1E" size="5.38">
    <point x="49.5" y="111.5" pressure="0.91"/>
    <point x="50.23" y="112.63" pressure="0.91"/>
  </stroke>
  <stroke id="1328" atlas="0" sx="360" sy="183" w="11" h="12" x="109" y="70" layer="1" colour="#B39A7E" size="5.38">
    <point x="114.5" y="75.5" pressure="0.91"/>
    <point x="114.26" y="76.82" pressure="0.91"/>
  </stroke>
  <stroke id="1329" atlas="0" sx="372" sy="183" w="11" h="12" x="239" y="114" layer="1" colour="#F6F5FF" size="5.38">
    <point x="244.5" y="120.5" pressure="0.91"/>
    <point x="244.45" y="119.16" pressure="0.91"/>
  </stroke>
  <stroke id="1330" atlas="0" sx="384" sy="183" w="11" h="12" x="48" y="62" layer="1" colour="#ADA19E" size="5.38">
    <point x="53.5" y="67.5" pressure="0.91"/>
    <point x="53.23" y="68.82" pressure="0.91"/>
  </stroke>
  <stroke id="1331" atlas="0" sx="396" sy="183" w="11" h="12" x="76" y="124" layer="1" colour="#695764" size="5.38">
    <point x="81.5" y="129.5" pressure="0.91"/>
    <point x="82.08" y="130.72" pressure="0.91"/>
  </stroke>
  <stroke id="1332" atlas="0" sx="408" sy="183" w="11" h="12" x="134" y="217" layer="1" colour="#99211F" size="5.38">
    <point x="139.5" y="223.5" pressure="0.91"/>
    <point x="139.65" y="222.16" pressure="0.91"/>
  </stroke>
  <stroke id="1333" atlas="0" sx="420" sy="183" w="11" h="12" x="96" y="107" layer="1" colour="#403B29" size="5.38">
    <point x="101.5" y="113.5" pressure="0.91"/>
    <point x="102.07" y="112.28" pressure="0.91"/>
  </stroke>
  <stroke id="1334" atlas="0" sx="432" sy="183" w="11" h="12" x="160" y="207" layer="1" colour="#C8A297" size="5.38">
    <point x="165.5" y="213.5" pressure="0.91"/>
    <point x="164.9" y="212.3" pressure="0.91"/>
  </stroke>
  <stroke id="1335" atlas="0" sx="533" sy="196" w="12" h="11" x="63" y="66" layer="1" colour="#9B978E" size="5.38">
    <point x="68.5" y="71.5" pressure="0.91"/>
    <point x="69.49" y="72.42" pressure="0.91"/>
  </stroke>
  <stroke id="1336" atlas="0" sx="546" sy="196" w="12" h="11" x="80" y="45" layer="1" colour="#B7ACA7" size="5.38">
    <point x="86.5" y="50.5" pressure="0.91"/>
    <point x="85.24" y="50.04" pressure="0.91"/>
  </stroke>
  <stroke id="1337" atlas="0" sx="444" sy="183" w="11" h="12" x="149" y="218" layer="1" colour="#E0D4C2" size="5.38">
    <point x="154.5" y="223.5" pressure="0.91"/>
    <point x="153.94" y="224.72" pressure="0.91"/>
  </stroke>
  <stroke id="1338" atlas="0" sx="456" sy="183" w="11" h="12" x="193" y="47" layer="1" colour="#A69A99" size="5.38">
    <point x="198.5" y="53.5" pressure="0.91"/>
    <point x="198.62" y="52.16" pressure="0.91"/>
  </stroke>
  <stroke id="1339" atlas="0" sx="559" sy="196" w="12" h="11" x="116" y="101" layer="1" colour="#E1CFA9" size="5.38">
    <point x="122.5" y="106.5" pressure="0.91"/>
    <point x="121.44" y="105.67" pressure="0.91"/>
  </stroke>
  <stroke id="1340" atlas="0" sx="468" sy="183" w="11" h="12" x="85" y="44" layer="1" colour="#9D938E" size="5.38">
    <point x="90.5" y="49.5" pressure="0.91"/>
    <point x="91.31" y="50.57" pressure="0.91"/>
  </stroke>
  <stroke id="1341" atlas="0" sx="480" sy="183" w="11" h="12" x="110" y="180" layer="1" colour="#C2823A" size="5.38">
    <point x="115.5" y="186.5" pressure="0.91"/>
    <point x="115.32" y="185.17" pressure="0.91"/>
  </stroke>
  <stroke id="1342" atlas="0" sx="492" sy="183" w="11" h="12" x="156" y="174" layer="1" colour="#130C09" size="5.38">
    <point x="161.5" y="180.5" pressure="0.91"/>
    <point x="161.2" y="179.19" pressure="0.91"/>
  </stroke>
  <stroke id="1343" atlas="0" sx="572" sy="196" w="12" h="11" x="191" y="215" layer="1" colour="#402C4A" size="5.38">
    <point x="197.5" y="220.5" pressure="0.91"/>
    <point x="196.16" y="220.4" pressure="0.91"/>
  </stroke>
  <stroke id="1344" atlas="0" sx="504" sy="183" w="11" h="12" x="235" y="83" layer="1" colour="#EBE9F0" size="5.38">
    <point x="240.5" y="89.5" pressure="0.91"/>
    <point x="240.37" y="88.16" pressure="0.91"/>
  </stroke>
  <stroke id="1345" atlas="0" sx="516" sy="183" w="11" h="12" x="201" y="24" layer="1" colour="#C1BBB4" size="5.38">
    <point x="206.5" y="29.5" pressure="0.91"/>
    <point x="205.68" y="30.57" pressure="0.91"/>
  </stroke>
  <stroke id="1346" atlas="0" sx="528" sy="183" w="11" h="12" x="253" y="58" layer="1" colour="#302504" size="5.38">
    <point x="258.5" y="63.5" pressure="0.91"/>
    <point x="258.82" y="64.81" pressure="0.91"/>
  </stroke>
  <stroke id="1347" atlas="0" sx="540" sy="183" w="11" h="12" x="214" y="176" layer="1" colour="#F7A583" size="5.38">
    <point x="219.5" y="181.5" pressure="0.91"/>
    <point x="220.32" y="182.56" pressure="0.91"/>
  </stroke>
  <stroke id="1348" atlas="0" sx="552" sy="183" w="11" h="12" x="218" y="156" layer="1" colour="#EBE2E4" size="5.38">
    <point x="223.5" y="162.5" pressure="0.91"/>
    <point x="224.3" y="161.42" pressure="0.91"/>
  </stroke>
  <stroke id="1349" atlas="0" sx="1545" sy="196" w="11" h="9" x="129" y="231" layer="1" colour="#D77241" size="5.38">
    <point x="134.5" y="236.5" pressure="0.91"/>
    <point x="135.36" y="237.53" pressure="0.91"/>
  </stroke>
  <stroke id="1350" atlas="0" sx="564" sy="183" w="11" h="12" x="48" y="159" layer="1" colour="#EB8B49" size="5.38">
    <point x="53.5" y="164.5" pressure="0.91"/>
    <point x="54.36" y="165.53" pressure="0.91"/>
  </stroke>
  <stroke id="1351" atlas="0" sx="576" sy="183" w="11" h="12" x="24" y="91" layer="1" colour="#5F0810" size="5.38">
    <point x="29.5" y="96.5" pressure="0.91"/>
    <point x="29.73" y="97.82" pressure="0.91"/>
  </stroke>
  <stroke id="1352" atlas="0" sx="585" sy="196" w="12" h="11" x="302" y="108" layer="1" colour="#B5ADA6" size="5.38">
    <point x="307.5" y="113.5" pressure="0.91"/>
    <point x="308.65" y="114.19" pressure="0.91"/>
  </stroke>
  <stroke id="1353" atlas="0" sx="1141" sy="196" w="10" h="11" x="310" y="227" layer="1" colour="#242424" size="5.38">
    <point x="315.5" y="232.5" pressure="0.91"/>
    <point x="316.85" y="232.5" pressure="0.91"/>
  </stroke>
  <stroke id="1354" atlas="0" sx="588" sy="183" w="11" h="12" x="214" y="115" layer="1" colour="#D0C5C1" size="5.38">
    <point x="219.5" y="121.5" pressure="0.91"/>
    <point x="218.59" y="120.51" pressure="0.91"/>
  </stroke>
  <stroke id="1355" atlas="0" sx="600" sy="183" w="11" h="12" x="56" y="28" layer="1" colour="#9D8F89" size="5.38">
    <point x="61.5" y="33.5" pressure="0.91"/>
    <point x="61.77" y="34.82" pressure="0.91"/>
  </stroke>
  <stroke id="1356" atlas="0" sx="612" sy="183" w="11" h="12" x="149" y="72" layer="1" colour="#C7A191" size="5.38">
    <point x="154.5" y="77.5" pressure="0.91"/>
    <point x="155.35" y="78.54" pressure="0.91"/>
  </stroke>
  <stroke id="1357" atlas="0" sx="1771" sy="196" w="11" h="7" x="51" y="233" layer="1" colour="#BD6032" size="5.38">
    <point x="56.5" y="239.5" pressure="0.91"/>
    <point x="56.28" y="238.17" pressure="0.91"/>
  </stroke>
  <stroke id="1358" atlas="0" sx="1783" sy="196" w="11" h="7" x="6" y="0" layer="1" colour="#0C0314" size="5.38">
    <point x="11.5" y="0.5" pressure="0.91"/>
    <point x="12.32" y="1.57" pressure="0.91"/>
  </stroke>
  <stroke id="1359" atlas="0" sx="624" sy="183" w="11" h="12" x="296" y="123" layer="1" colour="#C8C2B5" size="5.38">
    <point x="301.5" y="129.5" pressure="0.91"/>
    <point x="301.57" y="128.16" pressure="0.91"/>
  </stroke>
  <stroke id="1360" atlas="0" sx="636" sy="183" w="11" h="12" x="187" y="192" layer="1" colour="#B76036" size="5.38">
    <point x="192.5" y="197.5" pressure="0.91"/>
    <point x="192.4" y="198.84" pressure="0.91"/>
  </stroke>
  <stroke id="1361" atlas="0" sx="598" sy="196" w="12" h="11" x="119" y="27" layer="1" colour="#7E7449" size="5.38">
    <point x="124.5" y="32.5" pressure="0.91"/>
    <point x="125.75" y="32.99" pressure="0.91"/>
  </stroke>
  <stroke id="1362" atlas="0" sx="611" sy="196" w="12" h="11" x="52" y="158" layer="1" colour="#FC7564" size="5.38">
    <point x="57.5" y="163.5" pressure="0.91"/>
    <point x="58.84" y="163.36" pressure="0.91"/>
  </stroke>
  <stroke id="1363" atlas="0" sx="648" sy="183" w="11" h="12" x="84" y="35" layer="1" colour="#D9CBC3" size="5.38">
    <point x="89.5" y="40.5" pressure="0.91"/>
    <point x="90.32" y="41.57" pressure="0.91"/>
  </stroke>
  <stroke id="1364" atlas="0" sx="1944" sy="196" w="11" h="6" x="297" y="0" layer="1" colour="#69645C" size="5.38">
    <point x="302.5" y="0.5" pressure="0.91"/>
    <point x="302.24" y="0.0" pressure="0.91"/>
  </stroke>
  <stroke id="1365" atlas="0" sx="660" sy="183" w="11" h="12" x="40" y="64" layer="1" colour="#918983" size="5.38">
    <point x="45.5" y="69.5" pressure="0.91"/>
    <point x="45.45" y="70.84" pressure="0.91"/>
  </stroke>
  <stroke id="1366" atlas="0" sx="672" sy="183" w="11" h="12" x="48" y="225" layer="1" colour="#C84535" size="5.38">
    <point x="53.5" y="231.5" pressure="0.91"/>
    <point x="53.01" y="230.25" pressure="0.91"/>
  </stroke>
  <stroke id="1367" atlas="0" sx="684" sy="183" w="11" h="12" x="143" y="134" layer="1" colour="#000000" size="5.38">
    <point x="148.5" y="140.5" pressure="0.91"/>
    <point x="149.05" y="139.27" pressure="0.91"/>
  </stroke>
  <stroke id="1368" atlas="0" sx="696" sy="183" w="11" h="12" x="27" y="94" layer="1" colour="#8A0D0F" size="5.38">
    <point x="32.5" y="99.5" pressure="0.91"/>
    <point x="32.63" y="100.84" pressure="0.91"/>
  </stroke>
  <stroke id="1369" atlas="0" sx="624" sy="196" w="12" h="11" x="177" y="174" layer="1" colour="#97510C" size="5.38">
    <point x="183.5" y="179.5" pressure="0.91"/>
    <point x="182.37" y="180.22" pressure="0.91"/>
  </stroke>
  <stroke id="1370" atlas="0" sx="708" sy="183" w="11" h="12" x="1" y="20" layer="1" colour="#432B75" size="5.38">
    <point x="6.5" y="26.5" pressure="0.91"/>
    <point x="5.98" y="25.26" pressure="0.91"/>
  </stroke>
  <stroke id="1371" atlas="0" sx="720" sy="183" w="11" h="12" x="261" y="44" layer="1" colour="#743C08" size="5.38">
    <point x="266.5" y="49.5" pressure="0.91"/>
    <point x="267.24" y="50.63" pressure="0.91"/>
  </stroke>
  <stroke id="1372" atlas="0" sx="732" sy="183" w="11" h="12" x="300" y="25" layer="1" colour="#8B8988" size="5.38">
    <point x="305.5" y="31.5" pressure="0.91"/>
    <point x="304.85" y="30.32" pressure="0.91"/>
  </stroke>
  <stroke id="1373" atlas="0" sx="744" sy="183" w="11" h="12" x="14" y="87" layer="1" colour="#6E0C10" size="5.38">
    <point x="19.5" y="93.5" pressure="0.91"/>
    <point x="19.3" y="92.17" pressure="0.91"/>
  </stroke>
  <stroke id="1374" atlas="0" sx="756" sy="183" w="11" h="12" x="142" y="200" layer="1" colour="#D3503C" size="5.38">
    <point x="147.5" y="206.5" pressure="0.91"/>
    <point x="147.93" y="205.23" pressure="0.91"/>
  </stroke>
  <stroke id="1375" atlas="0" sx="768" sy="183" w="11" h="12" x="210" y="45" layer="1" colour="#C8BFB7" size="5.38">
    <point x="215.5" y="51.5" pressure="0.91"/>
    <point x="215.96" y="50.24" pressure="0.91"/>
  </stroke>
  <stroke id="1376" atlas="0" sx="637" sy="196" w="12" h="11" x="85" y="214" layer="1" colour="#FC555F" size="5.38">
    <point x="90.5" y="219.5" pressure="0.91"/>
    <point x="91.67" y="218.83" pressure="0.91"/>
  </stroke>
  <stroke id="1377" atlas="0" sx="650" sy="196" w="12" h="11" x="304" y="221" layer="1" colour="#000000" size="5.38">
    <point x="309.5" y="226.5" pressure="0.91"/>
    <point x="310.85" y="226.5" pressure="0.91"/>
  </stroke>
  <stroke id="1378" atlas="0" sx="663" sy="196" w="12" h="11" x="268" y="208" layer="1" colour="#0A0A0A" size="5.38">
    <point x="274.5" y="213.5" pressure="0.91"/>
    <point x="273.39" y="212.73" pressure="0.91"/>
  </stroke>
  <stroke id="1379" atlas="0" sx="676" sy="196" w="12" h="11" x="206" y="9" layer="1" colour="#DDD3CC" size="5.38">
    <point x="212.5" y="14.5" pressure="0.91"/>
    <point x="211.18" y="14.76" pressure="0.91"/>
  </stroke>
  <stroke id="1380" atlas="0" sx="689" sy="196" w="12" h="11" x="288" y="184" layer="1" colour="#1E1E1E" size="5.38">
    <point x="293.5" y="189.5" pressure="0.91"/>
    <point x="294.85" y="189.5" pressure="0.91"/>
  </stroke>
  <stroke id="1381" atlas="0" sx="780" sy="183" w="11" h="12" x="266" y="118" layer="1" colour="#BDBEC3" size="5.38">
    <point x="271.5" y="124.5" pressure="0.91"/>
    <point x="270.61" y="123.49" pressure="0.91"/>
  </stroke>
  <stroke id="1382" atlas="0" sx="792" sy="183" w="11" h="12" x="260" y="169" layer="1" colour="#1F1817" size="5.38">
    <point x="265.5" y="174.5" pressure="0.91"/>
    <point x="265.52" y="175.84" pressure="0.91"/>
  </stroke>
  <stroke id="1383" atlas="0" sx="702" sy="196" w="12" h="11" x="100" y="227" layer="1" colour="#A29298" size="5.38">
    <point x="105.5" y="232.5" pressure="0.91"/>
    <point x="106.84" y="232.45" pressure="0.91"/>
  </stroke>
  <stroke id="1384" atlas="0" sx="715" sy="196" w="12" h="11" x="208" y="104" layer="1" colour="#D0C2C2" size="5.38">
    <point x="213.5" y="109.5" pressure="0.91"/>
    <point x="214.52" y="108.63" pressure="0.91"/>
  </stroke>
  <stroke id="1385" atlas="0" sx="728" sy="196" w="12" h="11" x="172" y="153" layer="1" colour="#3D3533" size="5.38">
    <point x="177.5" y="158.5" pressure="0.91"/>
    <point x="178.64" y="159.21" pressure="0.91"/>
  </stroke>
  <stroke id="1386" atlas="0" sx="741" sy="196" w="12" h="11" x="150" y="97" layer="1" colour="#A47A68" size="5.38">
    <point x="155.5" y="102.5" pressure="0.91"/>
    <point x="156.58" y="101.69" pressure="0.91"/>
  </stroke>
  <stroke id="1387" atlas="0" sx="804" sy="183" w="11" h="12" x="63" y="53" layer="1" colour="#C9BCB8" size="5.38">
    <point x="68.5" y="58.5" pressure="0.91"/>
    <point x="68.27" y="59.82" pressure="0.91"/>
  </stroke>
  <stroke id="1388" atlas="0" sx="816" sy="183" w="11" h="12" x="146" y="76" layer="1" colour="#D49984" size="5.38">
    <point x="151.5" y="81.5" pressure="0.91"/>
    <point x="151.88" y="82.79" pressure="0.91"/>
  </stroke>
  <stroke id="1389" atlas="0" sx="828" sy="183" w="11" h="12" x="110" y="55" layer="1" colour="#90865D" size="5.38">
    <point x="115.5" y="60.5" pressure="0.91"/>
    <point x="115.15" y="61.8" pressure="0.91"/>
  </stroke>
  <stroke id="1390" atlas="0" sx="754" sy="196" w="12" h="11" x="118" y="97" layer="1" colour="#CCBF90" size="5.38">
    <point x="123.5" y="102.5" pressure="0.91"/>
    <point x="124.57" y="103.31" pressure="0.91"/>
  </stroke>
  <stroke id="1391" atlas="0" sx="840" sy="183" w="11" h="12" x="21" y="2" layer="1" colour="#6E6F5F" size="5.38">
    <point x="26.5" y="8.5" pressure="0.91"/>
    <point x="26.39" y="7.16" pressure="0.91"/>
  </stroke>
  <stroke id="1392" atlas="0" sx="852" sy="183" w="11" h="12" x="172" y="67" layer="1" colour="#555214" size="5.38">
    <point x="177.5" y="72.5" pressure="0.91"/>
    <point x="177.99" y="73.75" pressure="0.91"/>
  </stroke>
  <stroke id="1393" atlas="0" sx="767" sy="196" w="12" h="11" x="92" y="97" layer="1" colour="#000000" size="5.38">
    <point x="97.5" y="102.5" pressure="0.91"/>
    <point x="98.69" y="101.87" pressure="0.91"/>
  </stroke>
  <stroke id="1394" atlas="0" sx="780" sy="196" w="12" h="11" x="292" y="179" layer="1" colour="#121212" size="5.38">
    <point x="297.5" y="184.5" pressure="0.91"/>
    <point x="298.85" y="184.5" pressure="0.91"/>
  </stroke>
  <stroke id="1395" atlas="0" sx="793" sy="196" w="12" h="11" x="141" y="188" layer="1" colour="#B77157" size="5.38">
    <point x="146.5" y="193.5" pressure="0.91"/>
    <point x="147.81" y="193.81" pressure="0.91"/>
  </stroke>
  <stroke id="1396" atlas="0" sx="864" sy="183" w="11" h="12" x="7" y="186" layer="1" colour="#83230F" size="5.38">
    <point x="12.5" y="192.5" pressure="0.91"/>
    <point x="12.15" y="191.2" pressure="0.91"/>
  </stroke>
  <stroke id="1397" atlas="0" sx="806" sy="196" w="12" h="11" x="103" y="226" layer="1" colour="#E5D1E5" size="5.38">
    <point x="109.5" y="231.5" pressure="0.91"/>
    <point x="108.33" y="232.16" pressure="0.91"/>
  </stroke>
  <stroke id="1398" atlas="0" sx="876" sy="183" w="11" h="12" x="102" y="47" layer="1" colour="#52481E" size="5.38">
    <point x="107.5" y="53.5" pressure="0.91"/>
    <point x="108.34" y="52.45" pressure="0.91"/>
  </stroke>
  <stroke id="1399" atlas="0" sx="888" sy="183" w="11" h="12" x="263" y="169" layer="1" colour="#342F2D" size="5.38">
    <point x="268.5" y="174.5" pressure="0.91"/>
    <point x="268.73" y="175.83" pressure="0.91"/>
  </stroke>
  <stroke id="1400" atlas="0" sx="900" sy="183" w="11" h="12" x="57" y="143" layer="1" colour="#FF8F69" size="5.38">
    <point x="62.5" y="149.5" pressure="0.91"/>
    <point x="62.3" y="148.17" pressure="0.91"/>
  </stroke>
  <stroke id="1401" atlas="0" sx="912" sy="183" w="11" h="12" x="259" y="92" layer="1" colour="#000000" size="5.38">
    <point x="264.5" y="97.5" pressure="0.91"/>
    <point x="264.87" y="98.79" pressure="0.91"/>
  </stroke>
  <stroke id="1402" atlas="0" sx="924" sy="183" w="11" h="12" x="92" y="73" layer="1" colour="#BDB6B2" size="5.38">
    <point x="97.5" y="78.5" pressure="0.91"/>
    <point x="96.91" y="79.71" pressure="0.91"/>
  </stroke>
  <stroke id="1403" atlas="0" sx="936" sy="183" w="11" h="12" x="168" y="122" layer="1" colour="#211A1A" size="5.38">
    <point x="173.5" y="127.5" pressure="0.91"/>
    <point x="174.23" y="128.63" pressure="0.91"/>
  </stroke>
  <stroke id="1404" atlas="0" sx="948" sy="183" w="11" h="12" x="273" y="36" layer="1" colour="#C4C2C3" size="5.38">
    <point x="278.5" y="42.5" pressure="0.91"/>
    <point x="278.58" y="41.16" pressure="0.91"/>
  </stroke>
  <stroke id="1405" atlas="0" sx="960" sy="183" w="11" h="12" x="183" y="59" layer="1" colour="#CCC2B4" size="5.38">
    <point x="188.5" y="64.5" pressure="0.91"/>
    <point x="188.07" y="65.77" pressure="0.91"/>
  </stroke>
  <stroke id="1406" atlas="0" sx="972" sy="183" w="11" h="12" x="44" y="41" layer="1" colour="#B6ACA2" size="5.38">
    <point x="49.5" y="47.5" pressure="0.91"/>
    <point x="49.35" y="46.16" pressure="0.91"/>
  </stroke>
  <stroke id="1407" atlas="0" sx="984" sy="183" w="11" h="12" x="241" y="22" layer="1" colour="#7E6F64" size="5.38">
    <point x="246.5" y="28.5" pressure="0.91"/>
    <point x="246.67" y="27.17" pressure="0.91"/>
  </stroke>
  <stroke id="1408" atlas="0" sx="996" sy="183" w="11" h="12" x="305" y="155" layer="1" colour="#ABA09D" size="5.38">
    <point x="310.5" y="161.5" pressure="0.91"/>
    <point x="311.32" y="160.43" pressure="0.91"/>
  </stroke>
  <stroke id="1409" atlas="0" sx="819" sy="196" w="12" h="11" x="115" y="75" layer="1" colour="#E4B6A5" size="5.38">
    <point x="120.5" y="80.5" pressure="0.91"/>
    <point x="121.83" y="80.73" pressure="0.91"/>
  </stroke>
  <stroke id="1410" atlas="0" sx="832" sy="196" w="12" h="11" x="187" y="23" layer="1" colour="#CFC4C2" size="5.38">
    <point x="193.5" y="28.5" pressure="0.91"/>
    <point x="192.34" y="27.83" pressure="0.91"/>
  </stroke>
  <stroke id="1411" atlas="0" sx="1387" sy="183" w="7" h="12" x="0" y="166" layer="1" colour="#61160C" size="5.38">
    <point x="1.5" y="172.5" pressure="0.91"/>
    <point x="1.49" y="171.16" pressure="0.91"/>
  </stroke>
  <stroke id="1412" atlas="0" sx="845" sy="196" w="12" h="11" x="115" y="198" layer="1" colour="#F8503C" size="5.38">
    <point x="120.5" y="203.5" pressure="0.91"/>
    <point x="121.49" y="204.41" pressure="0.91"/>
  </stroke>
  <stroke id="1413" atlas="0" sx="1169" sy="196" w="7" h="11" x="0" y="205" layer="1" colour="#E9DCE6" size="5.38">
    <point x="0.5" y="210.5" pressure="0.91"/>
    <point x="1.84" y="210.52" pressure="0.91"/>
  </stroke>
  <stroke id="1414" atlas="0" sx="858" sy="196" w="12" h="11" x="49" y="60" layer="1" colour="#ABA79C" size="5.38">
    <point x="55.5" y="65.5" pressure="0.91"/>
    <point x="54.38" y="66.25" pressure="0.91"/>
  </stroke>
  <stroke id="1415" atlas="0" sx="1008" sy="183" w="11" h="12" x="35" y="204" layer="1" colour="#FF9C5D" size="5.38">
    <point x="40.5" y="209.5" pressure="0.91"/>
    <point x="39.86" y="210.69" pressure="0.91"/>
  </stroke>
  <stroke id="1416" atlas="0" sx="1402" sy="183" w="6" h="12" x="0" y="123" layer="1" colour="#E7DDE3" size="5.38">
    <point x="0.5" y="128.5" pressure="0.91"/>
    <point x="1.16" y="129.67" pressure="0.91"/>
  </stroke>
  <stroke id="1417" atlas="0" sx="1020" sy="183" w="11" h="12" x="135" y="221" layer="1" colour="#AC5715" size="5.38">
    <point x="140.5" y="227.5" pressure="0.91"/>
    <point x="140.63" y="226.16" pressure="0.91"/>
  </stroke>
  <stroke id="1418" atlas="0" sx="1032" sy="183" w="11" h="12" x="253" y="180" layer="1" colour="#141414" size="5.38">
    <point x="258.5" y="186.5" pressure="0.91"/>
    <point x="259.12" y="185.31" pressure="0.91"/>
  </stroke>
  <stroke id="1419" atlas="0" sx="871" sy="196" w="12" h="11" x="251" y="175" layer="1" colour="#2F1609" size="5.38">
    <point x="256.5" y="180.5" pressure="0.91"/>
    <point x="257.69" y="179.88" pressure="0.91"/>
  </stroke>
  <stroke id="1420" atlas="0" sx="1044" sy="183" w="11" h="12" x="174" y="178" layer="1" colour="#851908" size="5.38">
    <point x="179.5" y="183.5" pressure="0.91"/>
    <point x="178.79" y="184.64" pressure="0.91"/>
  </stroke>
  <stroke id="1421" atlas="0" sx="1795" sy="196" w="11" h="7" x="208" y="0" layer="1" colour="#BFBAB8" size="5.38">
    <point x="213.5" y="0.5" pressure="0.91"/>
    <point x="213.49" y="1.84" pressure="0.91"/>
  </stroke>
  <stroke id="1422" atlas="0" sx="884" sy="196" w="12" h="11" x="148" y="198" layer="1" colour="#765545" size="5.38">
    <point x="154.5" y="203.5" pressure="0.91"/>
    <point x="153.36" y="202.78" pressure="0.91"/>
  </stroke>
  <stroke id="1423" atlas="0" sx="1056" sy="183" w="11" h="12" x="179" y="108" layer="1" colour="#C0B8B5" size="5.38">
    <point x="184.5" y="114.5" pressure="0.91"/>
    <point x="184.71" y="113.17" pressure="0.91"/>
  </stroke>
  <stroke id="1424" atlas="0" sx="897" sy="196" w="12" h="11" x="137" y="95" layer="1" colour="#AE867B" size="5.38">
    <point x="143.5" y="100.5" pressure="0.91"/>
    <point x="142.35" y="99.8" pressure="0.91"/>
  </stroke>
  <stroke id="1425" atlas="0" sx="1068" sy="183" w="11" h="12" x="186" y="147" layer="1" colour="#BC5E59" size="5.38">
    <point x="191.5" y="152.5" pressure="0.91"/>
    <point x="191.85" y="153.8" pressure="0.91"/>
  </stroke>
  <stroke id="1426" atlas="0" sx="910" sy="196" w="12" h="11" x="66" y="62" layer="1" colour="#B4ADA7" size="5.38">
    <point x="71.5" y="67.5" pressure="0.91"/>
    <point x="72.79" y="67.88" pressure="0.91"/>
  </stroke>
  <stroke id="1427" atlas="0" sx="1080" sy="183" w="11" h="12" x="98" y="196" layer="1" colour="#D14F41" size="5.38">
    <point x="103.5" y="201.5" pressure="0.91"/>
    <point x="103.12" y="202.79" pressure="0.91"/>
  </stroke>
  <stroke id="1428" atlas="0" sx="1092" sy="183" w="11" h="12" x="198" y="142" layer="1" colour="#C7C0BF" size="5.38">
    <point x="203.5" y="148.5" pressure="0.91"/>
    <point x="204.42" y="147.52" pressure="0.91"/>
  </stroke>
  <stroke id="1429" atlas="0" sx="923" sy="196" w="12" h="11" x="307" y="205" layer="1" colour="#000000" size="5.38">
    <point x="312.5" y="210.5" pressure="0.91"/>
    <point x="313.85" y="210.5" pressure="0.91"/>
  </stroke>
  <stroke id="1430" atlas="0" sx="1552" sy="166" w="12" h="12" x="99" y="73" layer="1" colour="#BAB1B1" size="5.38">
    <point x="105.5" y="79.5" pressure="0.91"/>
    <point x="104.55" y="78.55" pressure="0.91"/>
  </stroke>
  <stroke id="1431" atlas="0" sx="1104" sy="183" w="11" h="12" x="256" y="28" layer="1" colour="#77621C" size="5.38">
    <point x="261.5" y="34.5" pressure="0.91"/>
    <point x="261.09" y="33.22" pressure="0.91"/>
  </stroke>
  <stroke id="1432" atlas="0" sx="1116" sy="183" w="11" h="12" x="95" y="61" layer="1" colour="#98806D" size="5.38">
    <point x="100.5" y="67.5" pressure="0.91"/>
    <point x="99.67" y="66.44" pressure="0.91"/>
  </stroke>
  <stroke id="1433" atlas="0" sx="1128" sy="183" w="11" h="12" x="31" y="95" layer="1" colour="#961E10" size="5.38">
    <point x="36.5" y="100.5" pressure="0.91"/>
    <point x="37.03" y="101.74" pressure="0.91"/>
  </stroke>
  <stroke id="1434" atlas="0" sx="1140" sy="183" w="11" h="12" x="48" y="123" layer="1" colour="#6C100C" size="5.38">
    <point x="53.5" y="128.5" pressure="0.91"/>
    <point x="53.6" y="129.84" pressure="0.91"/>
  </stroke>
  <stroke id="1435" atlas="0" sx="1152" sy="183" w="11" h="12" x="168" y="33" layer="1" colour="#1C1208" size="5.38">
    <point x="173.5" y="38.5" pressure="0.91"/>
    <point x="173.43" y="39.84" pressure="0.91"/>
  </stroke>
  <stroke id="1436" atlas="0" sx="1956" sy="196" w="11" h="6" x="252" y="0" layer="1" colour="#6D3611" size="5.38">
    <point x="257.5" y="0.5" pressure="0.91"/>
    <point x="257.64" y="0.0" pressure="0.91"/>
  </stroke>
  <stroke id="1437" atlas="0" sx="936" sy="196" w="12" h="11" x="188" y="134" layer="1" colour="#C9BEBF" size="5.38">
    <point x="193.5" y="139.5" pressure="0.91"/>
    <point x="194.84" y="139.56" pressure="0.91"/>
  </stroke>
  <stroke id="1438" atlas="0" sx="949" sy="196" w="12" h="11" x="39" y="192" layer="1" colour="#C77243" size="5.38">
    <point x="44.5" y="197.5" pressure="0.91"/>
    <point x="45.84" y="197.64" pressure="0.91"/>
  </stroke>
  <stroke id="1439" atlas="0" sx="962" sy="196" w="12" h="11" x="37" y="203" layer="1" colour="#E09751" size="5.38">
    <point x="43.5" y="208.5" pressure="0.91"/>
    <point x="42.16" y="208.51" pressure="0.91"/>
  </stroke>
  <stroke id="1440" atlas="0" sx="975" sy="196" w="12" h="11" x="289" y="181" layer="1" colour="#000000" size="5.38">
    <point x="294.5" y="186.5" pressure="0.91"/>
    <point x="295.85" y="186.5" pressure="0.91"/>
  </stroke>
  <stroke id="1441" atlas="0" sx="1164" sy="183" w="11" h="12" x="21" y="35" layer="1" colour="#A39792" size="5.38">
    <point x="26.5" y="41.5" pressure="0.91"/>
    <point x="26.19" y="40.19" pressure="0.91"/>
  </stroke>
  <stroke id="1442" atlas="0" sx="988" sy="196" w="12" h="11" x="148" y="46" layer="1" colour="#855A36" size="5.38">
    <point x="154.5" y="51.5" pressure="0.91"/>
    <point x="153.36" y="50.78" pressure="0.91"/>
  </stroke>
  <stroke id="1443" atlas="0" sx="1968" sy="196" w="8" h="6" x="0" y="234" layer="1" colour="#BFAFB7" size="5.38">
    <point x="2.5" y="239.5" pressure="0.91"/>
    <point x="3.04" y="239.99" pressure="0.91"/>
  </stroke>
  <stroke id="1444" atlas="0" sx="1001" sy="196" w="12" h="11" x="209" y="135" layer="1" colour="#CDCDD2" size="5.38">
    <point x="215.5" y="140.5" pressure="0.91"/>
    <point x="214.49" y="141.39" pressure="0.91"/>
  </stroke>
  <stroke id="1445" atlas="0" sx="1176" sy="183" w="11" h="12" x="121" y="14" layer="1" colour="#726E39" size="5.38">
    <point x="126.5" y="19.5" pressure="0.91"/>
    <point x="127.18" y="20.66" pressure="0.91"/>
  </stroke>
  <stroke id="1446" atlas="0" sx="1807" sy="196" w="11" h="7" x="164" y="233" layer="1" colour="#EAD3CA" size="5.38">
    <point x="169.5" y="239.5" pressure="0.91"/>
    <point x="169.48" y="238.16" pressure="0.91"/>
  </stroke>
  <stroke id="1447" atlas="0" sx="1014" sy="196" w="12" h="11" x="121" y="134" layer="1" colour="#0C0806" size="5.38">
    <point x="127.5" y="139.5" pressure="0.91"/>
    <point x="126.16" y="139.64" pressure="0.91"/>
  </stroke>
  <stroke id="1448" atlas="0" sx="1188" sy="183" w="11" h="12" x="96" y="5" layer="1" colour="#AFA5A4" size="5.38">
    <point x="101.5" y="10.5" pressure="0.91"/>
    <point x="101.11" y="11.79" pressure="0.91"/>
  </stroke>
  <stroke id="1449" atlas="0" sx="1200" sy="183" w="11" h="12" x="305" y="4" layer="1" colour="#988F89" size="5.38">
    <point x="310.5" y="10.5" pressure="0.91"/>
    <point x="309.58" y="9.52" pressure="0.91"/>
  </stroke>
  <stroke id="1450" atlas="0" sx="1027" sy="196" w="12" h="11" x="128" y="166" layer="1" colour="#190504" size="5.38">
    <point x="133.5" y="171.5" pressure="0.91"/>
    <point x="134.82" y="171.78" pressure="0.91"/>
  </stroke>
  <stroke id="1451" atlas="0" sx="1212" sy="183" w="11" h="12" x="13" y="97" layer="1" colour="#8A2222" size="5.38">
    <point x="18.5" y="103.5" pressure="0.91"/>
    <point x="17.76" y="102.37" pressure="0.91"/>
  </stroke>
  <stroke id="1452" atlas="0" sx="1040" sy="196" w="12" h="11" x="108" y="183" layer="1" colour="#F88E49" size="5.38">
    <point x="113.5" y="188.5" pressure="0.91"/>
    <point x="114.66" y="187.81" pressure="0.91"/>
  </stroke>
  <stroke id="1453" atlas="0" sx="1224" sy="183" w="11" h="12" x="89" y="203" layer="1" colour="#FE8E5C" size="5.38">
    <point x="94.5" y="208.5" pressure="0.91"/>
    <point x="94.94" y="209.77" pressure="0.91"/>
  </stroke>
  <stroke id="1454" atlas="0" sx="1409" sy="183" w="6" h="12" x="0" y="197" layer="1" colour="#DFD0DA" size="5.38">
    <point x="0.5" y="203.5" pressure="0.91"/>
    <point x="0.53" y="202.16" pressure="0.91"/>
  </stroke>
  <stroke id="1455" atlas="0" sx="1053" sy="196" w="12" h="11" x="187" y="57" layer="1" colour="#BAB2A7" size="5.38">
    <point x="192.5" y="62.5" pressure="0.91"/>
    <point x="193.58" y="61.7" pressure="0.91"/>
  </stroke>
  <stroke id="1456" atlas="0" sx="1236" sy="183" w="11" h="12" x="298" y="72" layer="1" colour="#A7A2A2" size="5.38">
    <point x="303.5" y="78.5" pressure="0.91"/>
    <point x="303.1" y="77.22" pressure="0.91"/>
  </stroke>
  <stroke id="1457" atlas="0" sx="1248" sy="183" w="11" h="12" x="279" y="27" layer="1" colour="#AFACA8" size="5.38">
    <point x="284.5" y="32.5" pressure="0.91"/>
    <point x="284.73" y="33.83" pressure="0.91"/>
  </stroke>
  <stroke id="1458" atlas="0" sx="1260" sy="183" w="11" h="12" x="242" y="14" layer="1" colour="#B1A380" size="5.38">
    <point x="247.5" y="20.5" pressure="0.91"/>
    <point x="247.69" y="19.17" pressure="0.91"/>
  </stroke>
  <stroke id="1459" atlas="0" sx="1177" sy="196" w="7" h="11" x="313" y="8" layer="1" colour="#89827D" size="5.38">
    <point x="319.5" y="13.5" pressure="0.91"/>
    <point x="318.23" y="13.06" pressure="0.91"/>
  </stroke>
  <stroke id="1460" atlas="0" sx="1066" sy="196" w="12" h="11" x="300" y="96" layer="1" colour="#E1DDCF" size="5.38">
    <point x="306.5" y="101.5" pressure="0.91"/>
    <point x="305.18" y="101.22" pressure="0.91"/>
  </stroke>
  <stroke id="1461" atlas="0" sx="1079" sy="196" w="12" h="11" x="287" y="187" layer="1" colour="#000000" size="5.38">
    <point x="292.5" y="192.5" pressure="0.91"/>
    <point x="293.85" y="192.5" pressure="0.91"/>
  </stroke>
  <stroke id="1462" atlas="0" sx="1092" sy="196" w="12" h="11" x="105" y="209" layer="1" colour="#BB444A" size="5.38">
    <point x="110.5" y="214.5" pressure="0.91"/>
    <point x="111.84" y="214.52" pressure="0.91"/>
  </stroke>
  <stroke id="1463" atlas="0" sx="1871" sy="196" w="12" h="6" x="71" y="0" layer="1" colour="#CAC4B9" size="5.38">
    <point x="77.5" y="0.5" pressure="0.91"/>
    <point x="76.16" y="0.4" pressure="0.91"/>
  </stroke>
  <stroke id="1464" atlas="0" sx="1272" sy="183" w="11" h="12" x="84" y="71" layer="1" colour="#E5DBD7" size="5.38">
    <point x="89.5" y="76.5" pressure="0.91"/>
    <point x="89.21" y="77.81" pressure="0.91"/>
  </stroke>
  <stroke id="1465" atlas="0" sx="1284" sy="183" w="11" h="12" x="8" y="208" layer="1" colour="#D5BDBF" size="5.38">
    <point x="13.5" y="214.5" pressure="0.91"/>
    <point x="13.35" y="213.16" pressure="0.91"/>
  </stroke>
  <stroke id="1466" atlas="0" sx="1296" sy="183" w="11" h="12" x="123" y="127" layer="1" colour="#010101" size="5.38">
    <point x="128.5" y="132.5" pressure="0.91"/>
    <point x="128.86" y="133.8" pressure="0.91"/>
  </stroke>
  <stroke id="1467" atlas="0" sx="1308" sy="183" w="11" h="12" x="17" y="120" layer="1" colour="#8E807D" size="5.38">
    <point x="22.5" y="126.5" pressure="0.91"/>
    <point x="21.62" y="125.48" pressure="0.91"/>
  </stroke>
  <stroke id="1468" atlas="0" sx="1185" sy="196" w="7" h="11" x="313" y="40" layer="1" colour="#C0C0C2" size="5.38">
    <point x="319.5" y="45.5" pressure="0.91"/>
    <point x="318.18" y="45.24" pressure="0.91"/>
  </stroke>
  <stroke id="1469" atlas="0" sx="1320" sy="183" w="11" h="12" x="289" y="78" layer="1" colour="#D9D5CE" size="5.38">
    <point x="294.5" y="84.5" pressure="0.91"/>
    <point x="293.78" y="83.36" pressure="0.91"/>
  </stroke>
  <stroke id="1470" atlas="0" sx="1105" sy="196" w="12" h="11" x="245" y="163" layer="1" colour="#3D322F" size="5.38">
    <point x="251.5" y="168.5" pressure="0.91"/>
    <point x="250.19" y="168.82" pressure="0.91"/>
  </stroke>
  <stroke id="1471" atlas="0" sx="1332" sy="183" w="11" h="12" x="137" y="141" layer="1" colour="#001F05" size="5.38">
    <point x="142.5" y="147.5" pressure="0.91"/>
    <point x="143.15" y="146.32" pressure="0.91"/>
  </stroke>
  <stroke id="1472" atlas="0" sx="1344" sy="183" w="11" h="12" x="187" y="169" layer="1" colour="#A94A1D" size="5.38">
    <point x="192.5" y="174.5" pressure="0.91"/>
    <point x="192.49" y="175.84" pressure="0.91"/>
  </stroke>
  <stroke id="1473" atlas="0" sx="1356" sy="183" w="11" h="12" x="258" y="46" layer="1" colour="#3C3204" size="5.38">
    <point x="263.5" y="52.5" pressure="0.91"/>
    <point x="264.16" y="51.33" pressure="0.91"/>
  </stroke>
  <stroke id="1474" atlas="0" sx="1193" sy="196" w="7" h="11" x="313" y="11" layer="1" colour="#736D6A" size="5.38">
    <point x="319.5" y="16.5" pressure="0.91"/>
    <point x="318.19" y="16.19" pressure="0.91"/>
  </stroke>
</painting>
