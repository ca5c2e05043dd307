<?xml version="1.0" encoding="UTF-8"?>
<painting version="1" width="320" height="240" image="painting.png">
  <atlas id="0" file="strokes-0.png"/>
  <stroke id="0" atlas="0" sx="1836" sy="0" w="16" h="18" x="168" y="92" layer="0" colour="#B4ADAC" size="10.52">
    <point x="176.5" y="102.5" pressure="0.91"/>
    <point x="175.54" y="100.05" pressure="0.91"/>
  </stroke>
  <stroke id="1" atlas="0" sx="102" sy="131" w="18" h="16" x="123" y="106" layer="0" colour="#8E8969" size="10.52">
    <point x="130.5" y="114.5" pressure="0.91"/>
    <point x="133.1" y="114.08" pressure="0.91"/>
  </stroke>
  <stroke id="2" atlas="0" sx="1853" sy="0" w="16" h="18" x="41" y="26" layer="0" colour="#BDB6A7" size="10.52">
    <point x="49.5" y="36.5" pressure="0.91"/>
    <point x="49.25" y="33.88" pressure="0.91"/>
  </stroke>
  <stroke id="3" atlas="0" sx="19" sy="95" w="17" h="17" x="236" y="58" layer="0" colour="#C2C4CB" size="10.52">
    <point x="245.5" y="67.5" pressure="0.91"/>
    <point x="243.52" y="65.77" pressure="0.91"/>
  </stroke>
  <stroke id="4" atlas="0" sx="1870" sy="0" w="16" h="18" x="211" y="123" layer="0" colour="#C8C4C5" size="10.52">
    <point x="218.5" y="133.5" pressure="0.91"/>
    <point x="218.99" y="130.92" pressure="0.91"/>
  </stroke>
  <stroke id="5" atlas="0" sx="37" sy="95" w="17" h="17" x="35" y="92" layer="0" colour="#A24F39" size="10.52">
    <point x="42.5" y="99.5" pressure="0.91"/>
    <point x="44.03" y="101.64" pressure="0.91"/>
  </stroke>
  <stroke id="6" atlas="0" sx="196" sy="211" w="15" h="8" x="70" y="232" layer="0" colour="#BC4C24" size="10.52">
    <point x="77.5" y="239.5" pressure="0.91"/>
    <point x="77.45" y="239.99" pressure="0.91"/>
  </stroke>
  <stroke id="7" atlas="0" sx="1887" sy="0" w="16" h="18" x="24" y="107" layer="0" colour="#750B1D" size="10.52">
    <point x="32.5" y="114.5" pressure="0.91"/>
    <point x="32.28" y="117.12" pressure="0.91"/>
  </stroke>
  <stroke id="8" atlas="0" sx="1020" sy="57" w="15" h="18" x="195" y="198" layer="0" colour="#BC3B39" size="10.52">
    <point x="202.5" y="205.5" pressure="0.91"/>
    <point x="202.43" y="208.13" pressure="0.91"/>
  </stroke>
  <stroke id="9" atlas="0" sx="1904" sy="0" w="16" h="18" x="302" y="121" layer="0" colour="#948F85" size="10.52">
    <point x="310.5" y="131.5" pressure="0.91"/>
    <point x="309.53" y="129.05" pressure="0.91"/>
  </stroke>
  <stroke id="10" atlas="0" sx="1921" sy="0" w="16" h="18" x="5" y="130" layer="0" colour="#A1918F" size="10.52">
    <point x="13.5" y="140.5" pressure="0.91"/>
    <point x="13.14" y="137.9" pressure="0.91"/>
  </stroke>
  <stroke id="11" atlas="0" sx="1938" sy="0" w="16" h="18" x="230" y="158" layer="0" colour="#A09792" size="10.52">
    <point x="238.5" y="165.5" pressure="0.91"/>
    <point x="237.38" y="167.88" pressure="0.91"/>
  </stroke>
  <stroke id="12" atlas="0" sx="55" sy="95" w="17" h="17" x="268" y="197" layer="0" colour="#050505" size="10.52">
    <point x="277.5" y="206.5" pressure="0.91"/>
    <point x="275.5" y="204.79" pressure="0.91"/>
  </stroke>
  <stroke id="13" atlas="0" sx="1955" sy="0" w="16" h="18" x="124" y="95" layer="0" colour="#EDBBB5" size="10.52">
    <point x="131.5" y="102.5" pressure="0.91"/>
    <point x="131.96" y="105.09" pressure="0.91"/>
  </stroke>
  <stroke id="14" atlas="0" sx="73" sy="95" w="17" h="17" x="166" y="50" layer="0" colour="#060301" size="10.52">
    <point x="173.5" y="57.5" pressure="0.91"/>
    <point x="175.02" y="59.65" pressure="0.91"/>
  </stroke>
  <stroke id="15" atlas="0" sx="420" sy="183" w="16" h="12" x="42" y="228" layer="0" colour="#F65157" size="10.52">
    <point x="50.5" y="238.5" pressure="0.91"/>
    <point x="49.76" y="235.98" pressure="0.91"/>
  </stroke>
  <stroke id="16" atlas="0" sx="1972" sy="0" w="16" h="18" x="142" y="120" layer="0" colour="#0E0908" size="10.52">
    <point x="149.5" y="130.5" pressure="0.91"/>
    <point x="150.2" y="127.96" pressure="0.91"/>
  </stroke>
  <stroke id="17" atlas="0" sx="1989" sy="0" w="16" h="18" x="108" y="125" layer="0" colour="#000000" size="10.52">
    <point x="115.5" y="135.5" pressure="0.91"/>
    <point x="116.17" y="132.96" pressure="0.91"/>
  </stroke>
  <stroke id="18" atlas="0" sx="1036" sy="57" w="15" h="18" x="128" y="123" layer="0" colour="#1F1310" size="10.52">
    <point x="135.5" y="133.5" pressure="0.91"/>
    <point x="135.64" y="130.87" pressure="0.91"/>
  </stroke>
  <stroke id="19" atlas="0" sx="121" sy="131" w="18" h="16" x="254" y="144" layer="0" colour="#0B0B0A" size="10.52">
    <point x="261.5" y="151.5" pressure="0.91"/>
    <point x="263.89" y="152.6" pressure="0.91"/>
  </stroke>
  <stroke id="20" atlas="0" sx="140" sy="131" w="18" h="16" x="73" y="71" layer="0" colour="#B0A5A7" size="10.52">
    <point x="83.5" y="78.5" pressure="0.91"/>
    <point x="80.99" y="79.29" pressure="0.91"/>
  </stroke>
  <stroke id="21" atlas="0" sx="91" sy="95" w="17" h="17" x="122" y="193" layer="0" colour="#D97A26" size="10.52">
    <point x="131.5" y="202.5" pressure="0.91"/>
    <point x="129.86" y="200.45" pressure="0.91"/>
  </stroke>
  <stroke id="22" atlas="0" sx="0" sy="0" w="17" h="18" x="117" y="97" layer="0" colour="#E1C4A3" size="10.52">
    <point x="126.5" y="107.5" pressure="0.91"/>
    <point x="125.31" y="105.15" pressure="0.91"/>
  </stroke>
  <stroke id="23" atlas="0" sx="1969" sy="198" w="18" h="9" x="206" y="231" layer="0" colour="#0C1000" size="10.52">
    <point x="213.5" y="238.5" pressure="0.91"/>
    <point x="215.92" y="239.52" pressure="0.91"/>
  </stroke>
  <stroke id="24" atlas="0" sx="525" sy="166" w="18" h="15" x="299" y="189" layer="0" colour="#000000" size="10.52">
    <point x="306.5" y="196.5" pressure="0.91"/>
    <point x="309.13" y="196.5" pressure="0.91"/>
  </stroke>
  <stroke id="25" atlas="0" sx="18" sy="0" w="17" h="18" x="183" y="171" layer="0" colour="#D6682E" size="10.52">
    <point x="192.5" y="178.5" pressure="0.91"/>
    <point x="191.31" y="180.84" pressure="0.91"/>
  </stroke>
  <stroke id="26" atlas="0" sx="2006" sy="0" w="16" h="18" x="207" y="176" layer="0" colour="#D86A43" size="10.52">
    <point x="214.5" y="183.5" pressure="0.91"/>
    <point x="214.96" y="186.09" pressure="0.91"/>
  </stroke>
  <stroke id="27" atlas="0" sx="629" sy="76" w="18" h="17" x="231" y="129" layer="0" colour="#B4AFB4" size="10.52">
    <point x="238.5" y="138.5" pressure="0.91"/>
    <point x="240.69" y="137.05" pressure="0.91"/>
  </stroke>
  <stroke id="28" atlas="0" sx="1052" sy="57" w="15" h="18" x="6" y="167" layer="0" colour="#640B16" size="10.52">
    <point x="13.5" y="177.5" pressure="0.91"/>
    <point x="13.61" y="174.87" pressure="0.91"/>
  </stroke>
  <stroke id="29" atlas="0" sx="52" sy="211" w="18" h="8" x="222" y="232" layer="0" colour="#120A06" size="10.52">
    <point x="229.5" y="239.5" pressure="0.91"/>
    <point x="231.85" y="239.99" pressure="0.91"/>
  </stroke>
  <stroke id="30" atlas="0" sx="648" sy="76" w="18" h="17" x="296" y="111" layer="0" colour="#948B85" size="10.52">
    <point x="303.5" y="120.5" pressure="0.91"/>
    <point x="305.78" y="119.18" pressure="0.91"/>
  </stroke>
  <stroke id="31" atlas="0" sx="2023" sy="0" w="16" h="18" x="126" y="129" layer="0" colour="#18110A" size="10.52">
    <point x="133.5" y="139.5" pressure="0.91"/>
    <point x="133.67" y="136.88" pressure="0.91"/>
  </stroke>
  <stroke id="32" atlas="0" sx="109" sy="95" w="17" h="17" x="288" y="213" layer="0" colour="#1D1D1D" size="10.52">
    <point x="297.5" y="222.5" pressure="0.91"/>
    <point x="295.64" y="220.65" pressure="0.91"/>
  </stroke>
  <stroke id="33" atlas="0" sx="159" sy="131" w="18" h="16" x="167" y="37" layer="0" colour="#705120" size="10.52">
    <point x="177.5" y="44.5" pressure="0.91"/>
    <point x="174.89" y="44.84" pressure="0.91"/>
  </stroke>
  <stroke id="34" atlas="0" sx="0" sy="19" w="16" h="18" x="265" y="107" layer="0" colour="#8A877C" size="10.52">
    <point x="273.5" y="114.5" pressure="0.91"/>
    <point x="273.18" y="117.11" pressure="0.91"/>
  </stroke>
  <stroke id="35" atlas="0" sx="17" sy="19" w="16" h="18" x="223" y="164" layer="0" colour="#807669" size="10.52">
    <point x="230.5" y="174.5" pressure="0.91"/>
    <point x="231.37" y="172.02" pressure="0.91"/>
  </stroke>
  <stroke id="36" atlas="0" sx="36" sy="0" w="17" h="18" x="27" y="84" layer="0" colour="#5D121F" size="10.52">
    <point x="34.5" y="91.5" pressure="0.91"/>
    <point x="35.9" y="93.73" pressure="0.91"/>
  </stroke>
  <stroke id="37" atlas="0" sx="667" sy="76" w="18" h="17" x="114" y="114" layer="0" colour="#352C14" size="10.52">
    <point x="121.5" y="121.5" pressure="0.91"/>
    <point x="123.72" y="122.91" pressure="0.91"/>
  </stroke>
  <stroke id="38" atlas="0" sx="34" sy="19" w="16" h="18" x="10" y="14" layer="0" colour="#0C0724" size="10.52">
    <point x="17.5" y="21.5" pressure="0.91"/>
    <point x="18.49" y="23.94" pressure="0.91"/>
  </stroke>
  <stroke id="39" atlas="0" sx="544" sy="166" w="18" h="15" x="135" y="0" layer="0" colour="#9C958F" size="10.52">
    <point x="142.5" y="7.5" pressure="0.91"/>
    <point x="145.13" y="7.58" pressure="0.91"/>
  </stroke>
  <stroke id="40" atlas="0" sx="51" sy="19" w="16" h="18" x="299" y="136" layer="0" colour="#BBADA9" size="10.52">
    <point x="306.5" y="146.5" pressure="0.91"/>
    <point x="307.61" y="144.11" pressure="0.91"/>
  </stroke>
  <stroke id="41" atlas="0" sx="127" sy="95" w="17" h="17" x="209" y="156" layer="0" colour="#CFC5BD" size="10.52">
    <point x="216.5" y="163.5" pressure="0.91"/>
    <point x="218.32" y="165.4" pressure="0.91"/>
  </stroke>
  <stroke id="42" atlas="0" sx="145" sy="95" w="17" h="17" x="23" y="204" layer="0" colour="#F96C5F" size="10.52">
    <point x="32.5" y="213.5" pressure="0.91"/>
    <point x="30.95" y="211.37" pressure="0.91"/>
  </stroke>
  <stroke id="43" atlas="0" sx="178" sy="131" w="18" h="16" x="37" y="36" layer="0" colour="#C2B8AB" size="10.52">
    <point x="47.5" y="44.5" pressure="0.91"/>
    <point x="45.11" y="43.41" pressure="0.91"/>
  </stroke>
  <stroke id="44" atlas="0" sx="563" sy="166" w="18" h="15" x="277" y="177" layer="0" colour="#131313" size="10.52">
    <point x="284.5" y="184.5" pressure="0.91"/>
    <point x="287.13" y="184.37" pressure="0.91"/>
  </stroke>
  <stroke id="45" atlas="0" sx="197" sy="131" w="18" h="16" x="136" y="60" layer="0" colour="#977368" size="10.52">
    <point x="146.5" y="67.5" pressure="0.91"/>
    <point x="143.96" y="68.19" pressure="0.91"/>
  </stroke>
  <stroke id="46" atlas="0" sx="163" sy="95" w="17" h="17" x="77" y="86" layer="0" colour="#BDB7B9" size="10.52">
    <point x="84.5" y="95.5" pressure="0.91"/>
    <point x="86.63" y="93.95" pressure="0.91"/>
  </stroke>
  <stroke id="47" atlas="0" sx="68" sy="19" w="16" h="18" x="296" y="35" layer="0" colour="#959497" size="10.52">
    <point x="304.5" y="45.5" pressure="0.91"/>
    <point x="303.38" y="43.12" pressure="0.91"/>
  </stroke>
  <stroke id="48" atlas="0" sx="181" sy="95" w="17" h="17" x="163" y="100" layer="0" colour="#F2EAE5" size="10.52">
    <point x="172.5" y="109.5" pressure="0.91"/>
    <point x="170.85" y="107.45" pressure="0.91"/>
  </stroke>
  <stroke id="49" atlas="0" sx="1779" sy="166" w="17" h="15" x="270" y="225" layer="0" colour="#D9D9D6" size="10.52">
    <point x="277.5" y="232.5" pressure="0.91"/>
    <point x="279.66" y="234.0" pressure="0.91"/>
  </stroke>
  <stroke id="50" atlas="0" sx="85" sy="19" w="16" h="18" x="90" y="44" layer="0" colour="#A07D66" size="10.52">
    <point x="97.5" y="54.5" pressure="0.91"/>
    <point x="97.85" y="51.89" pressure="0.91"/>
  </stroke>
  <stroke id="51" atlas="0" sx="102" sy="19" w="16" h="18" x="142" y="3" layer="0" colour="#D3C59C" size="10.52">
    <point x="149.5" y="13.5" pressure="0.91"/>
    <point x="149.72" y="10.88" pressure="0.91"/>
  </stroke>
  <stroke id="52" atlas="0" sx="216" sy="131" w="18" h="16" x="8" y="201" layer="0" colour="#875645" size="10.52">
    <point x="18.5" y="208.5" pressure="0.91"/>
    <point x="16.11" y="209.6" pressure="0.91"/>
  </stroke>
  <stroke id="53" atlas="0" sx="27" sy="131" w="11" h="17" x="309" y="80" layer="0" colour="#B6AFAF" size="10.52">
    <point x="319.5" y="89.5" pressure="0.91"/>
    <point x="317.16" y="88.3" pressure="0.91"/>
  </stroke>
  <stroke id="54" atlas="0" sx="235" sy="131" w="18" h="16" x="99" y="113" layer="0" colour="#080404" size="10.52">
    <point x="109.5" y="121.5" pressure="0.91"/>
    <point x="106.91" y="121.02" pressure="0.91"/>
  </stroke>
  <stroke id="55" atlas="0" sx="119" sy="19" w="16" h="18" x="153" y="141" layer="0" colour="#2A2725" size="10.52">
    <point x="161.5" y="148.5" pressure="0.91"/>
    <point x="161.12" y="151.1" pressure="0.91"/>
  </stroke>
  <stroke id="56" atlas="0" sx="686" sy="76" w="18" h="17" x="288" y="154" layer="0" colour="#817D78" size="10.52">
    <point x="295.5" y="163.5" pressure="0.91"/>
    <point x="297.84" y="162.3" pressure="0.91"/>
  </stroke>
  <stroke id="57" atlas="0" sx="181" sy="198" w="16" h="11" x="209" y="0" layer="0" colour="#F4EAE8" size="10.52">
    <point x="216.5" y="0.5" pressure="0.91"/>
    <point x="216.78" y="3.12" pressure="0.91"/>
  </stroke>
  <stroke id="58" atlas="0" sx="54" sy="0" w="17" h="18" x="105" y="2" layer="0" colour="#ECE7DD" size="10.52">
    <point x="112.5" y="12.5" pressure="0.91"/>
    <point x="113.9" y="10.27" pressure="0.91"/>
  </stroke>
  <stroke id="59" atlas="0" sx="136" sy="19" w="16" h="18" x="23" y="46" layer="0" colour="#310B49" size="10.52">
    <point x="31.5" y="53.5" pressure="0.91"/>
    <point x="31.17" y="56.11" pressure="0.91"/>
  </stroke>
  <stroke id="60" atlas="0" sx="153" sy="19" w="16" h="18" x="13" y="166" layer="0" colour="#5C0A28" size="10.52">
    <point x="20.5" y="173.5" pressure="0.91"/>
    <point x="21.28" y="176.01" pressure="0.91"/>
  </stroke>
  <stroke id="61" atlas="0" sx="582" sy="166" w="18" h="15" x="76" y="54" layer="0" colour="#B9AFAB" size="10.52">
    <point x="86.5" y="61.5" pressure="0.91"/>
    <point x="83.87" y="61.45" pressure="0.91"/>
  </stroke>
  <stroke id="62" atlas="0" sx="199" sy="95" w="17" h="17" x="118" y="215" layer="0" colour="#C46249" size="10.52">
    <point x="125.5" y="222.5" pressure="0.91"/>
    <point x="127.39" y="224.33" pressure="0.91"/>
  </stroke>
  <stroke id="63" atlas="0" sx="217" sy="95" w="17" h="17" x="70" y="98" layer="0" colour="#CCC7CD" size="10.52">
    <point x="77.5" y="107.5" pressure="0.91"/>
    <point x="79.06" y="105.38" pressure="0.91"/>
  </stroke>
  <stroke id="64" atlas="0" sx="254" sy="131" w="18" h="16" x="102" y="93" layer="0" colour="#000000" size="10.52">
    <point x="109.5" y="100.5" pressure="0.91"/>
    <point x="112.02" y="101.24" pressure="0.91"/>
  </stroke>
  <stroke id="65" atlas="0" sx="235" sy="95" w="17" h="17" x="282" y="76" layer="0" colour="#C3BCB8" size="10.52">
    <point x="291.5" y="85.5" pressure="0.91"/>
    <point x="289.96" y="83.37" pressure="0.91"/>
  </stroke>
  <stroke id="66" atlas="0" sx="273" sy="131" w="18" h="16" x="297" y="215" layer="0" colour="#101010" size="10.52">
    <point x="307.5" y="223.5" pressure="0.91"/>
    <point x="304.96" y="222.82" pressure="0.91"/>
  </stroke>
  <stroke id="67" atlas="0" sx="170" sy="19" w="16" h="18" x="179" y="160" layer="0" colour="#672715" size="10.52">
    <point x="186.5" y="167.5" pressure="0.91"/>
    <point x="187.02" y="170.08" pressure="0.91"/>
  </stroke>
  <stroke id="68" atlas="0" sx="292" sy="131" w="18" h="16" x="141" y="140" layer="0" colour="#2A2415" size="10.52">
    <point x="151.5" y="148.5" pressure="0.91"/>
    <point x="148.92" y="148.0" pressure="0.91"/>
  </stroke>
  <stroke id="69" atlas="0" sx="253" sy="95" w="17" h="17" x="105" y="194" layer="0" colour="#FF5E45" size="10.52">
    <point x="114.5" y="203.5" pressure="0.91"/>
    <point x="112.52" y="201.77" pressure="0.91"/>
  </stroke>
  <stroke id="70" atlas="0" sx="311" sy="131" w="18" h="16" x="81" y="27" layer="0" colour="#AAA09A" size="10.52">
    <point x="88.5" y="34.5" pressure="0.91"/>
    <point x="90.99" y="35.35" pressure="0.91"/>
  </stroke>
  <stroke id="71" atlas="0" sx="187" sy="19" w="16" h="18" x="228" y="66" layer="0" colour="#C7C1C3" size="10.52">
    <point x="236.5" y="73.5" pressure="0.91"/>
    <point x="236.23" y="76.12" pressure="0.91"/>
  </stroke>
  <stroke id="72" atlas="0" sx="330" sy="131" w="18" h="16" x="110" y="147" layer="0" colour="#4D4C44" size="10.52">
    <point x="120.5" y="154.5" pressure="0.91"/>
    <point x="117.93" y="155.04" pressure="0.91"/>
  </stroke>
  <stroke id="73" atlas="0" sx="1068" sy="57" w="15" h="18" x="115" y="128" layer="0" colour="#160A0A" size="10.52">
    <point x="122.5" y="135.5" pressure="0.91"/>
    <point x="122.37" y="138.13" pressure="0.91"/>
  </stroke>
  <stroke id="74" atlas="0" sx="705" sy="76" w="18" h="17" x="272" y="207" layer="0" colour="#000000" size="10.52">
    <point x="282.5" y="216.5" pressure="0.91"/>
    <point x="280.22" y="215.18" pressure="0.91"/>
  </stroke>
  <stroke id="75" atlas="0" sx="271" sy="95" w="17" h="17" x="189" y="206" layer="0" colour="#DA6161" size="10.52">
    <point x="198.5" y="213.5" pressure="0.91"/>
    <point x="196.69" y="215.41" pressure="0.91"/>
  </stroke>
  <stroke id="76" atlas="0" sx="507" sy="166" w="8" h="16" x="0" y="183" layer="0" colour="#E6AEB3" size="10.52">
    <point x="0.5" y="191.5" pressure="0.91"/>
    <point x="0.0" y="190.75" pressure="0.91"/>
  </stroke>
  <stroke id="77" atlas="0" sx="601" sy="166" w="18" h="15" x="34" y="147" layer="0" colour="#E09B67" size="10.52">
    <point x="44.5" y="154.5" pressure="0.91"/>
    <point x="41.87" y="154.55" pressure="0.91"/>
  </stroke>
  <stroke id="78" atlas="0" sx="289" sy="95" w="17" h="17" x="46" y="75" layer="0" colour="#B6ABA5" size="10.52">
    <point x="55.5" y="82.5" pressure="0.91"/>
    <point x="53.68" y="84.4" pressure="0.91"/>
  </stroke>
  <stroke id="79" atlas="0" sx="72" sy="0" w="17" h="18" x="260" y="23" layer="0" colour="#5C2911" size="10.52">
    <point x="269.5" y="30.5" pressure="0.91"/>
    <point x="268.18" y="32.78" pressure="0.91"/>
  </stroke>
  <stroke id="80" atlas="0" sx="1084" sy="57" w="15" h="18" x="169" y="191" layer="0" colour="#9E2B14" size="10.52">
    <point x="176.5" y="201.5" pressure="0.91"/>
    <point x="176.59" y="198.87" pressure="0.91"/>
  </stroke>
  <stroke id="81" atlas="0" sx="1100" sy="57" w="15" h="18" x="238" y="87" layer="0" colour="#F1F0F8" size="10.52">
    <point x="245.5" y="97.5" pressure="0.91"/>
    <point x="245.44" y="94.87" pressure="0.91"/>
  </stroke>
  <stroke id="82" atlas="0" sx="93" sy="131" w="8" h="17" x="312" y="145" layer="0" colour="#A49694" size="10.52">
    <point x="319.5" y="154.5" pressure="0.91"/>
    <point x="319.99" y="153.15" pressure="0.91"/>
  </stroke>
  <stroke id="83" atlas="0" sx="307" sy="95" w="17" h="17" x="99" y="13" layer="0" colour="#D5CFC5" size="10.52">
    <point x="106.5" y="22.5" pressure="0.91"/>
    <point x="108.51" y="20.8" pressure="0.91"/>
  </stroke>
  <stroke id="84" atlas="0" sx="204" sy="19" w="16" h="18" x="282" y="157" layer="0" colour="#9B9490" size="10.52">
    <point x="289.5" y="164.5" pressure="0.91"/>
    <point x="289.77" y="167.12" pressure="0.91"/>
  </stroke>
  <stroke id="85" atlas="0" sx="724" sy="76" w="18" h="17" x="285" y="141" layer="0" colour="#BFBAAE" size="10.52">
    <point x="292.5" y="150.5" pressure="0.91"/>
    <point x="294.76" y="149.16" pressure="0.91"/>
  </stroke>
  <stroke id="86" atlas="0" sx="325" sy="95" w="17" h="17" x="215" y="172" layer="0" colour="#E0C5B6" size="10.52">
    <point x="222.5" y="179.5" pressure="0.91"/>
    <point x="224.39" y="181.33" pressure="0.91"/>
  </stroke>
  <stroke id="87" atlas="0" sx="221" sy="19" w="16" h="18" x="226" y="97" layer="0" colour="#EADFD8" size="10.52">
    <point x="233.5" y="104.5" pressure="0.91"/>
    <point x="233.75" y="107.12" pressure="0.91"/>
  </stroke>
  <stroke id="88" atlas="0" sx="743" sy="76" w="18" h="17" x="50" y="189" layer="0" colour="#FE9A55" size="10.52">
    <point x="57.5" y="196.5" pressure="0.91"/>
    <point x="59.76" y="197.84" pressure="0.91"/>
  </stroke>
  <stroke id="89" atlas="0" sx="90" sy="0" w="17" h="18" x="154" y="218" layer="0" colour="#F3E6D9" size="10.52">
    <point x="161.5" y="225.5" pressure="0.91"/>
    <point x="162.7" y="227.84" pressure="0.91"/>
  </stroke>
  <stroke id="90" atlas="0" sx="1116" sy="57" w="15" h="18" x="184" y="189" layer="0" colour="#E5773D" size="10.52">
    <point x="191.5" y="196.5" pressure="0.91"/>
    <point x="191.46" y="199.13" pressure="0.91"/>
  </stroke>
  <stroke id="91" atlas="0" sx="349" sy="131" w="18" h="16" x="144" y="30" layer="0" colour="#B7AA78" size="10.52">
    <point x="154.5" y="37.5" pressure="0.91"/>
    <point x="151.88" y="37.76" pressure="0.91"/>
  </stroke>
  <stroke id="92" atlas="0" sx="368" sy="131" w="18" h="16" x="209" y="53" layer="0" colour="#EFE6D7" size="10.52">
    <point x="219.5" y="61.5" pressure="0.91"/>
    <point x="216.88" y="61.26" pressure="0.91"/>
  </stroke>
  <stroke id="93" atlas="0" sx="238" sy="19" w="16" h="18" x="232" y="76" layer="0" colour="#CBC9D0" size="10.52">
    <point x="240.5" y="83.5" pressure="0.91"/>
    <point x="239.92" y="86.07" pressure="0.91"/>
  </stroke>
  <stroke id="94" atlas="0" sx="263" sy="166" w="16" h="16" x="51" y="224" layer="0" colour="#F47736" size="10.52">
    <point x="58.5" y="234.5" pressure="0.91"/>
    <point x="59.5" y="232.07" pressure="0.91"/>
  </stroke>
  <stroke id="95" atlas="0" sx="255" sy="19" w="16" h="18" x="238" y="118" layer="0" colour="#C6C3C9" size="10.52">
    <point x="245.5" y="128.5" pressure="0.91"/>
    <point x="245.9" y="125.9" pressure="0.91"/>
  </stroke>
  <stroke id="96" atlas="0" sx="762" sy="76" w="18" h="17" x="53" y="146" layer="0" colour="#EEAC5B" size="10.52">
    <point x="60.5" y="153.5" pressure="0.91"/>
    <point x="62.8" y="154.77" pressure="0.91"/>
  </stroke>
  <stroke id="97" atlas="0" sx="343" sy="95" w="17" h="17" x="67" y="75" layer="0" colour="#D4C9C5" size="10.52">
    <point x="76.5" y="82.5" pressure="0.91"/>
    <point x="74.7" y="84.42" pressure="0.91"/>
  </stroke>
  <stroke id="98" atlas="0" sx="272" sy="19" w="16" h="18" x="279" y="37" layer="0" colour="#B5B2B4" size="10.52">
    <point x="287.5" y="44.5" pressure="0.91"/>
    <point x="286.83" y="47.04" pressure="0.91"/>
  </stroke>
  <stroke id="99" atlas="0" sx="387" sy="131" w="18" h="16" x="171" y="178" layer="0" colour="#D5221E" size="10.52">
    <point x="181.5" y="185.5" pressure="0.91"/>
    <point x="179.06" y="186.48" pressure="0.91"/>
  </stroke>
  <stroke id="100" atlas="0" sx="406" sy="131" w="18" h="16" x="99" y="150" layer="0" colour="#41312F" size="10.52">
    <point x="106.5" y="157.5" pressure="0.91"/>
    <point x="108.99" y="158.34" pressure="0.91"/>
  </stroke>
  <stroke id="101" atlas="0" sx="361" sy="95" w="17" h="17" x="192" y="218" layer="0" colour="#927C9F" size="10.52">
    <point x="199.5" y="227.5" pressure="0.91"/>
    <point x="201.54" y="225.84" pressure="0.91"/>
  </stroke>
  <stroke id="102" atlas="0" sx="352" sy="76" w="14" h="18" x="306" y="92" layer="0" colour="#9B9692" size="10.52">
    <point x="314.5" y="102.5" pressure="0.91"/>
    <point x="314.13" y="99.9" pressure="0.91"/>
  </stroke>
  <stroke id="103" atlas="0" sx="289" sy="19" w="16" h="18" x="279" y="55" layer="0" colour="#CEC7C7" size="10.52">
    <point x="287.5" y="62.5" pressure="0.91"/>
    <point x="286.87" y="65.05" pressure="0.91"/>
  </stroke>
  <stroke id="104" atlas="0" sx="781" sy="76" w="18" h="17" x="76" y="153" layer="0" colour="#A96729" size="10.52">
    <point x="86.5" y="162.5" pressure="0.91"/>
    <point x="84.26" y="161.12" pressure="0.91"/>
  </stroke>
  <stroke id="105" atlas="0" sx="390" sy="166" w="12" h="16" x="308" y="24" layer="0" colour="#817D7F" size="10.52">
    <point x="318.5" y="32.5" pressure="0.91"/>
    <point x="316.04" y="31.57" pressure="0.91"/>
  </stroke>
  <stroke id="106" atlas="0" sx="1132" sy="57" w="15" h="18" x="48" y="148" layer="0" colour="#FF8564" size="10.52">
    <point x="55.5" y="158.5" pressure="0.91"/>
    <point x="55.35" y="155.87" pressure="0.91"/>
  </stroke>
  <stroke id="107" atlas="0" sx="425" sy="131" w="18" h="16" x="65" y="5" layer="0" colour="#C6BDB4" size="10.52">
    <point x="75.5" y="12.5" pressure="0.91"/>
    <point x="72.89" y="12.83" pressure="0.91"/>
  </stroke>
  <stroke id="108" atlas="0" sx="379" sy="95" w="17" h="17" x="80" y="148" layer="0" colour="#8D3E33" size="10.52">
    <point x="89.5" y="157.5" pressure="0.91"/>
    <point x="87.87" y="155.44" pressure="0.91"/>
  </stroke>
  <stroke id="109" atlas="0" sx="306" sy="19" w="16" h="18" x="13" y="77" layer="0" colour="#810C3C" size="10.52">
    <point x="21.5" y="87.5" pressure="0.91"/>
    <point x="20.77" y="84.97" pressure="0.91"/>
  </stroke>
  <stroke id="110" atlas="0" sx="323" sy="19" w="16" h="18" x="12" y="179" layer="0" colour="#470F09" size="10.52">
    <point x="20.5" y="186.5" pressure="0.91"/>
    <point x="20.09" y="189.1" pressure="0.91"/>
  </stroke>
  <stroke id="111" atlas="0" sx="340" sy="19" w="16" h="18" x="277" y="14" layer="0" colour="#D3C9C6" size="10.52">
    <point x="284.5" y="24.5" pressure="0.91"/>
    <point x="284.92" y="21.9" pressure="0.91"/>
  </stroke>
  <stroke id="112" atlas="0" sx="357" sy="19" w="16" h="18" x="184" y="87" layer="0" colour="#EAE2DA" size="10.52">
    <point x="192.5" y="97.5" pressure="0.91"/>
    <point x="192.1" y="94.9" pressure="0.91"/>
  </stroke>
  <stroke id="113" atlas="0" sx="346" sy="166" w="14" h="16" x="306" y="0" layer="0" colour="#655F5B" size="10.52">
    <point x="315.5" y="8.5" pressure="0.91"/>
    <point x="314.19" y="6.22" pressure="0.91"/>
  </stroke>
  <stroke id="114" atlas="0" sx="397" sy="95" w="17" h="17" x="27" y="140" layer="0" colour="#A58C84" size="10.52">
    <point x="34.5" y="149.5" pressure="0.91"/>
    <point x="36.15" y="147.45" pressure="0.91"/>
  </stroke>
  <stroke id="115" atlas="0" sx="620" sy="166" w="18" h="15" x="19" y="8" layer="0" colour="#7C7077" size="10.52">
    <point x="26.5" y="15.5" pressure="0.91"/>
    <point x="29.13" y="15.5" pressure="0.91"/>
  </stroke>
  <stroke id="116" atlas="0" sx="1148" sy="57" w="15" h="18" x="298" y="58" layer="0" colour="#989494" size="10.52">
    <point x="305.5" y="68.5" pressure="0.91"/>
    <point x="305.51" y="65.87" pressure="0.91"/>
  </stroke>
  <stroke id="117" atlas="0" sx="108" sy="0" w="17" h="18" x="57" y="119" layer="0" colour="#D5D0D6" size="10.52">
    <point x="64.5" y="126.5" pressure="0.91"/>
    <point x="65.7" y="128.84" pressure="0.91"/>
  </stroke>
  <stroke id="118" atlas="0" sx="800" sy="76" w="18" h="17" x="32" y="8" layer="0" colour="#D7D4C8" size="10.52">
    <point x="42.5" y="17.5" pressure="0.91"/>
    <point x="40.17" y="16.29" pressure="0.91"/>
  </stroke>
  <stroke id="119" atlas="0" sx="444" sy="131" w="18" h="16" x="87" y="160" layer="0" colour="#D13A37" size="10.52">
    <point x="97.5" y="168.5" pressure="0.91"/>
    <point x="95.0" y="167.68" pressure="0.91"/>
  </stroke>
  <stroke id="120" atlas="0" sx="2020" sy="166" w="17" h="14" x="112" y="226" layer="0" colour="#9989BA" size="10.52">
    <point x="119.5" y="236.5" pressure="0.91"/>
    <point x="120.91" y="234.28" pressure="0.91"/>
  </stroke>
  <stroke id="121" atlas="0" sx="463" sy="131" w="18" h="16" x="36" y="166" layer="0" colour="#E99B53" size="10.52">
    <point x="43.5" y="173.5" pressure="0.91"/>
    <point x="45.96" y="174.43" pressure="0.91"/>
  </stroke>
  <stroke id="122" atlas="0" sx="639" sy="166" w="18" h="15" x="223" y="56" layer="0" colour="#EADFD6" size="10.52">
    <point x="233.5" y="63.5" pressure="0.91"/>
    <point x="230.87" y="63.38" pressure="0.91"/>
  </stroke>
  <stroke id="123" atlas="0" sx="415" sy="95" w="17" h="17" x="127" y="73" layer="0" colour="#B69380" size="10.52">
    <point x="136.5" y="82.5" pressure="0.91"/>
    <point x="134.88" y="80.43" pressure="0.91"/>
  </stroke>
  <stroke id="124" atlas="0" sx="482" sy="131" w="18" h="16" x="32" y="180" layer="0" colour="#EC5749" size="10.52">
    <point x="42.5" y="188.5" pressure="0.91"/>
    <point x="40.12" y="187.38" pressure="0.91"/>
  </stroke>
  <stroke id="125" atlas="0" sx="374" sy="19" w="16" h="18" x="269" y="6" layer="0" colour="#BEB3AE" size="10.52">
    <point x="276.5" y="13.5" pressure="0.91"/>
    <point x="276.83" y="16.11" pressure="0.91"/>
  </stroke>
  <stroke id="126" atlas="0" sx="433" sy="95" w="17" h="17" x="284" y="122" layer="0" colour="#A09E92" size="10.52">
    <point x="291.5" y="131.5" pressure="0.91"/>
    <point x="293.46" y="129.74" pressure="0.91"/>
  </stroke>
  <stroke id="127" atlas="0" sx="819" sy="76" w="18" h="17" x="72" y="47" layer="0" colour="#C7C2B8" size="10.52">
    <point x="82.5" y="56.5" pressure="0.91"/>
    <point x="80.17" y="55.28" pressure="0.91"/>
  </stroke>
  <stroke id="128" atlas="0" sx="501" sy="131" w="18" h="16" x="250" y="184" layer="0" colour="#000000" size="10.52">
    <point x="257.5" y="192.5" pressure="0.91"/>
    <point x="260.05" y="191.86" pressure="0.91"/>
  </stroke>
  <stroke id="129" atlas="0" sx="391" sy="19" w="16" h="18" x="190" y="4" layer="0" colour="#B7ADA9" size="10.52">
    <point x="198.5" y="14.5" pressure="0.91"/>
    <point x="197.69" y="12.0" pressure="0.91"/>
  </stroke>
  <stroke id="130" atlas="0" sx="451" sy="95" w="17" h="17" x="113" y="12" layer="0" colour="#816255" size="10.52">
    <point x="120.5" y="21.5" pressure="0.91"/>
    <point x="122.36" y="19.64" pressure="0.91"/>
  </stroke>
  <stroke id="131" atlas="0" sx="469" sy="95" w="17" h="17" x="36" y="107" layer="0" colour="#951B14" size="10.52">
    <point x="45.5" y="116.5" pressure="0.91"/>
    <point x="43.74" y="114.54" pressure="0.91"/>
  </stroke>
  <stroke id="132" atlas="0" sx="1164" sy="57" w="15" h="18" x="200" y="186" layer="0" colour="#C85136" size="10.52">
    <point x="207.5" y="196.5" pressure="0.91"/>
    <point x="207.62" y="193.87" pressure="0.91"/>
  </stroke>
  <stroke id="133" atlas="0" sx="453" sy="76" w="12" h="18" x="308" y="119" layer="0" colour="#7E7572" size="10.52">
    <point x="315.5" y="129.5" pressure="0.91"/>
    <point x="316.06" y="126.93" pressure="0.91"/>
  </stroke>
  <stroke id="134" atlas="0" sx="408" sy="19" w="16" h="18" x="269" y="72" layer="0" colour="#AEAAA8" size="10.52">
    <point x="276.5" y="79.5" pressure="0.91"/>
    <point x="277.3" y="82.01" pressure="0.91"/>
  </stroke>
  <stroke id="135" atlas="0" sx="520" sy="131" w="18" h="16" x="28" y="2" layer="0" colour="#ACA8A8" size="10.52">
    <point x="38.5" y="10.5" pressure="0.91"/>
    <point x="36.09" y="9.45" pressure="0.91"/>
  </stroke>
  <stroke id="136" atlas="0" sx="539" sy="131" w="18" h="16" x="55" y="63" layer="0" colour="#D5C6C3" size="10.52">
    <point x="62.5" y="71.5" pressure="0.91"/>
    <point x="65.07" y="70.93" pressure="0.91"/>
  </stroke>
  <stroke id="137" atlas="0" sx="558" sy="131" w="18" h="16" x="180" y="218" layer="0" colour="#A69DAD" size="10.52">
    <point x="187.5" y="225.5" pressure="0.91"/>
    <point x="189.87" y="226.63" pressure="0.91"/>
  </stroke>
  <stroke id="138" atlas="0" sx="487" sy="95" w="17" h="17" x="143" y="211" layer="0" colour="#BE977A" size="10.52">
    <point x="152.5" y="218.5" pressure="0.91"/>
    <point x="150.49" y="220.2" pressure="0.91"/>
  </stroke>
  <stroke id="139" atlas="0" sx="126" sy="0" w="17" h="18" x="203" y="9" layer="0" colour="#DDD5CC" size="10.52">
    <point x="212.5" y="19.5" pressure="0.91"/>
    <point x="211.08" y="17.29" pressure="0.91"/>
  </stroke>
  <stroke id="140" atlas="0" sx="144" sy="0" w="17" h="18" x="298" y="29" layer="0" colour="#939194" size="10.52">
    <point x="307.5" y="39.5" pressure="0.91"/>
    <point x="306.14" y="37.25" pressure="0.91"/>
  </stroke>
  <stroke id="141" atlas="0" sx="577" sy="131" w="18" h="16" x="197" y="130" layer="0" colour="#ECE6E7" size="10.52">
    <point x="204.5" y="138.5" pressure="0.91"/>
    <point x="207.12" y="138.25" pressure="0.91"/>
  </stroke>
  <stroke id="142" atlas="0" sx="437" sy="183" w="16" h="12" x="23" y="0" layer="0" colour="#807B7B" size="10.52">
    <point x="31.5" y="1.5" pressure="0.91"/>
    <point x="31.05" y="4.09" pressure="0.91"/>
  </stroke>
  <stroke id="143" atlas="0" sx="505" sy="95" w="17" h="17" x="234" y="68" layer="0" colour="#D5D4DA" size="10.52">
    <point x="243.5" y="77.5" pressure="0.91"/>
    <point x="241.69" y="75.59" pressure="0.91"/>
  </stroke>
  <stroke id="144" atlas="0" sx="596" sy="131" w="18" h="16" x="11" y="24" layer="0" colour="#35295C" size="10.52">
    <point x="21.5" y="31.5" pressure="0.91"/>
    <point x="18.88" y="31.67" pressure="0.91"/>
  </stroke>
  <stroke id="145" atlas="0" sx="0" sy="211" w="16" h="9" x="277" y="231" layer="0" colour="#CAC9C7" size="10.52">
    <point x="284.5" y="238.5" pressure="0.91"/>
    <point x="285.06" y="239.99" pressure="0.91"/>
  </stroke>
  <stroke id="146" atlas="0" sx="425" sy="19" w="16" h="18" x="273" y="57" layer="0" colour="#959391" size="10.52">
    <point x="280.5" y="67.5" pressure="0.91"/>
    <point x="280.74" y="64.88" pressure="0.91"/>
  </stroke>
  <stroke id="147" atlas="0" sx="162" sy="0" w="17" h="18" x="249" y="139" layer="0" colour="#3E3A39" size="10.52">
    <point x="256.5" y="149.5" pressure="0.91"/>
    <point x="257.68" y="147.15" pressure="0.91"/>
  </stroke>
  <stroke id="148" atlas="0" sx="658" sy="166" w="18" h="15" x="169" y="106" layer="0" colour="#D7CBCA" size="10.52">
    <point x="176.5" y="113.5" pressure="0.91"/>
    <point x="179.13" y="113.54" pressure="0.91"/>
  </stroke>
  <stroke id="149" atlas="0" sx="615" sy="131" w="18" h="16" x="104" y="221" layer="0" colour="#9089B5" size="10.52">
    <point x="114.5" y="228.5" pressure="0.91"/>
    <point x="111.99" y="229.27" pressure="0.91"/>
  </stroke>
  <stroke id="150" atlas="0" sx="523" sy="95" w="17" h="17" x="161" y="172" layer="0" colour="#3C0D13" size="10.52">
    <point x="170.5" y="179.5" pressure="0.91"/>
    <point x="168.36" y="181.03" pressure="0.91"/>
  </stroke>
  <stroke id="151" atlas="0" sx="1180" sy="57" w="15" h="18" x="289" y="62" layer="0" colour="#E4DEDA" size="10.52">
    <point x="296.5" y="72.5" pressure="0.91"/>
    <point x="296.61" y="69.87" pressure="0.91"/>
  </stroke>
  <stroke id="152" atlas="0" sx="442" sy="19" w="16" h="18" x="101" y="57" layer="0" colour="#533213" size="10.52">
    <point x="108.5" y="64.5" pressure="0.91"/>
    <point x="109.07" y="67.07" pressure="0.91"/>
  </stroke>
  <stroke id="153" atlas="0" sx="180" sy="0" w="17" h="18" x="22" y="35" layer="0" colour="#23202D" size="10.52">
    <point x="29.5" y="45.5" pressure="0.91"/>
    <point x="30.94" y="43.3" pressure="0.91"/>
  </stroke>
  <stroke id="154" atlas="0" sx="541" sy="95" w="17" h="17" x="55" y="195" layer="0" colour="#E95148" size="10.52">
    <point x="62.5" y="202.5" pressure="0.91"/>
    <point x="64.33" y="204.39" pressure="0.91"/>
  </stroke>
  <stroke id="155" atlas="0" sx="459" sy="19" w="16" h="18" x="289" y="81" layer="0" colour="#EBE8DE" size="10.52">
    <point x="297.5" y="91.5" pressure="0.91"/>
    <point x="296.67" y="89.01" pressure="0.91"/>
  </stroke>
  <stroke id="156" atlas="0" sx="198" sy="0" w="17" h="18" x="16" y="90" layer="0" colour="#7A0C21" size="10.52">
    <point x="25.5" y="100.5" pressure="0.91"/>
    <point x="24.15" y="98.24" pressure="0.91"/>
  </stroke>
  <stroke id="157" atlas="0" sx="559" sy="95" w="17" h="17" x="186" y="143" layer="0" colour="#B78267" size="10.52">
    <point x="193.5" y="150.5" pressure="0.91"/>
    <point x="195.29" y="152.42" pressure="0.91"/>
  </stroke>
  <stroke id="158" atlas="0" sx="677" sy="166" w="18" h="15" x="288" y="178" layer="0" colour="#212121" size="10.52">
    <point x="295.5" y="185.5" pressure="0.91"/>
    <point x="298.13" y="185.48" pressure="0.91"/>
  </stroke>
  <stroke id="159" atlas="0" sx="634" sy="131" w="18" h="16" x="117" y="141" layer="0" colour="#3B2F22" size="10.52">
    <point x="127.5" y="148.5" pressure="0.91"/>
    <point x="124.94" y="149.12" pressure="0.91"/>
  </stroke>
  <stroke id="160" atlas="0" sx="577" sy="95" w="17" h="17" x="40" y="80" layer="0" colour="#D4CCBF" size="10.52">
    <point x="47.5" y="87.5" pressure="0.91"/>
    <point x="49.6" y="89.08" pressure="0.91"/>
  </stroke>
  <stroke id="161" atlas="0" sx="476" sy="19" w="16" h="18" x="249" y="115" layer="0" colour="#797773" size="10.52">
    <point x="256.5" y="122.5" pressure="0.91"/>
    <point x="256.74" y="125.12" pressure="0.91"/>
  </stroke>
  <stroke id="162" atlas="0" sx="653" sy="131" w="18" h="16" x="219" y="98" layer="0" colour="#EFE4D7" size="10.52">
    <point x="226.5" y="106.5" pressure="0.91"/>
    <point x="228.92" y="105.48" pressure="0.91"/>
  </stroke>
  <stroke id="163" atlas="0" sx="696" sy="166" w="18" h="15" x="34" y="225" layer="0" colour="#DF4143" size="10.52">
    <point x="44.5" y="232.5" pressure="0.91"/>
    <point x="41.87" y="232.52" pressure="0.91"/>
  </stroke>
  <stroke id="164" atlas="0" sx="493" sy="19" w="16" h="18" x="20" y="215" layer="0" colour="#F7A27E" size="10.52">
    <point x="28.5" y="225.5" pressure="0.91"/>
    <point x="27.98" y="222.92" pressure="0.91"/>
  </stroke>
  <stroke id="165" atlas="0" sx="838" sy="76" w="18" h="17" x="81" y="110" layer="0" colour="#615C57" size="10.52">
    <point x="91.5" y="117.5" pressure="0.91"/>
    <point x="89.28" y="118.91" pressure="0.91"/>
  </stroke>
  <stroke id="166" atlas="0" sx="715" sy="166" w="18" h="15" x="257" y="195" layer="0" colour="#000000" size="10.52">
    <point x="264.5" y="202.5" pressure="0.91"/>
    <point x="267.13" y="202.5" pressure="0.91"/>
  </stroke>
  <stroke id="167" atlas="0" sx="672" sy="131" w="18" h="16" x="144" y="100" layer="0" colour="#A18C60" size="10.52">
    <point x="151.5" y="108.5" pressure="0.91"/>
    <point x="153.92" y="107.48" pressure="0.91"/>
  </stroke>
  <stroke id="168" atlas="0" sx="1196" sy="57" w="15" h="18" x="55" y="110" layer="0" colour="#E9E8EB" size="10.52">
    <point x="62.5" y="117.5" pressure="0.91"/>
    <point x="62.62" y="120.13" pressure="0.91"/>
  </stroke>
  <stroke id="169" atlas="0" sx="595" sy="95" w="17" h="17" x="134" y="205" layer="0" colour="#A44327" size="10.52">
    <point x="141.5" y="214.5" pressure="0.91"/>
    <point x="143.13" y="212.44" pressure="0.91"/>
  </stroke>
  <stroke id="170" atlas="0" sx="691" sy="131" w="18" h="16" x="197" y="213" layer="0" colour="#8D5758" size="10.52">
    <point x="204.5" y="220.5" pressure="0.91"/>
    <point x="207.1" y="220.92" pressure="0.91"/>
  </stroke>
  <stroke id="171" atlas="0" sx="510" sy="19" w="16" h="18" x="60" y="134" layer="0" colour="#E0655A" size="10.52">
    <point x="67.5" y="144.5" pressure="0.91"/>
    <point x="67.94" y="141.91" pressure="0.91"/>
  </stroke>
  <stroke id="172" atlas="0" sx="613" sy="95" w="17" h="17" x="86" y="138" layer="0" colour="#6E5B60" size="10.52">
    <point x="93.5" y="145.5" pressure="0.91"/>
    <point x="95.16" y="147.54" pressure="0.91"/>
  </stroke>
  <stroke id="173" atlas="0" sx="527" sy="19" w="16" h="18" x="260" y="141" layer="0" colour="#9F9C93" size="10.52">
    <point x="267.5" y="148.5" pressure="0.91"/>
    <point x="268.38" y="150.98" pressure="0.91"/>
  </stroke>
  <stroke id="174" atlas="0" sx="216" sy="0" w="17" h="18" x="113" y="120" layer="0" colour="#000000" size="10.52">
    <point x="120.5" y="127.5" pressure="0.91"/>
    <point x="121.79" y="129.79" pressure="0.91"/>
  </stroke>
  <stroke id="175" atlas="0" sx="234" sy="0" w="17" h="18" x="50" y="5" layer="0" colour="#B0AEAC" size="10.52">
    <point x="59.5" y="12.5" pressure="0.91"/>
    <point x="58.13" y="14.75" pressure="0.91"/>
  </stroke>
  <stroke id="176" atlas="0" sx="544" sy="19" w="16" h="18" x="210" y="211" layer="0" colour="#CC5527" size="10.52">
    <point x="217.5" y="218.5" pressure="0.91"/>
    <point x="218.24" y="221.02" pressure="0.91"/>
  </stroke>
  <stroke id="177" atlas="0" sx="252" sy="0" w="17" h="18" x="199" y="121" layer="0" colour="#D4D0D1" size="10.52">
    <point x="208.5" y="131.5" pressure="0.91"/>
    <point x="207.27" y="129.18" pressure="0.91"/>
  </stroke>
  <stroke id="178" atlas="0" sx="561" sy="19" w="16" h="18" x="47" y="102" layer="0" colour="#8F7F7A" size="10.52">
    <point x="54.5" y="109.5" pressure="0.91"/>
    <point x="55.34" y="111.99" pressure="0.91"/>
  </stroke>
  <stroke id="179" atlas="0" sx="578" sy="19" w="16" h="18" x="132" y="17" layer="0" colour="#B9A179" size="10.52">
    <point x="139.5" y="24.5" pressure="0.91"/>
    <point x="139.95" y="27.09" pressure="0.91"/>
  </stroke>
  <stroke id="180" atlas="0" sx="710" sy="131" w="18" h="16" x="96" y="210" layer="0" colour="#C26472" size="10.52">
    <point x="103.5" y="218.5" pressure="0.91"/>
    <point x="105.91" y="217.45" pressure="0.91"/>
  </stroke>
  <stroke id="181" atlas="0" sx="734" sy="166" w="18" h="15" x="240" y="207" layer="0" colour="#726D6B" size="10.52">
    <point x="250.5" y="214.5" pressure="0.91"/>
    <point x="247.87" y="214.41" pressure="0.91"/>
  </stroke>
  <stroke id="182" atlas="0" sx="595" sy="19" w="16" h="18" x="118" y="185" layer="0" colour="#C9472E" size="10.52">
    <point x="126.5" y="195.5" pressure="0.91"/>
    <point x="125.75" y="192.98" pressure="0.91"/>
  </stroke>
  <stroke id="183" atlas="0" sx="270" sy="0" w="17" h="18" x="92" y="114" layer="0" colour="#3E3C2B" size="10.52">
    <point x="101.5" y="124.5" pressure="0.91"/>
    <point x="100.14" y="122.25" pressure="0.91"/>
  </stroke>
  <stroke id="184" atlas="0" sx="612" sy="19" w="16" h="18" x="281" y="148" layer="0" colour="#8D8781" size="10.52">
    <point x="288.5" y="155.5" pressure="0.91"/>
    <point x="289.35" y="157.99" pressure="0.91"/>
  </stroke>
  <stroke id="185" atlas="0" sx="89" sy="198" w="18" h="11" x="28" y="0" layer="0" colour="#8F8B8C" size="10.52">
    <point x="38.5" y="2.5" pressure="0.91"/>
    <point x="35.93" y="3.04" pressure="0.91"/>
  </stroke>
  <stroke id="186" atlas="0" sx="314" sy="166" w="15" h="16" x="305" y="157" layer="0" colour="#786E6E" size="10.52">
    <point x="312.5" y="165.5" pressure="0.91"/>
    <point x="315.08" y="164.97" pressure="0.91"/>
  </stroke>
  <stroke id="187" atlas="0" sx="729" sy="131" w="18" h="16" x="302" y="100" layer="0" colour="#E1DAD3" size="10.52">
    <point x="309.5" y="108.5" pressure="0.91"/>
    <point x="312.1" y="108.07" pressure="0.91"/>
  </stroke>
  <stroke id="188" atlas="0" sx="631" sy="95" w="17" h="17" x="196" y="146" layer="0" colour="#DAB1AE" size="10.52">
    <point x="203.5" y="153.5" pressure="0.91"/>
    <point x="205.28" y="155.43" pressure="0.91"/>
  </stroke>
  <stroke id="189" atlas="0" sx="1212" sy="57" w="15" h="18" x="279" y="102" layer="0" colour="#A7A398" size="10.52">
    <point x="286.5" y="109.5" pressure="0.91"/>
    <point x="286.64" y="112.13" pressure="0.91"/>
  </stroke>
  <stroke id="190" atlas="0" sx="629" sy="19" w="16" h="18" x="300" y="75" layer="0" colour="#B9B2B2" size="10.52">
    <point x="308.5" y="85.5" pressure="0.91"/>
    <point x="307.83" y="82.96" pressure="0.91"/>
  </stroke>
  <stroke id="191" atlas="0" sx="646" sy="19" w="16" h="18" x="78" y="140" layer="0" colour="#7B4E42" size="10.52">
    <point x="86.5" y="150.5" pressure="0.91"/>
    <point x="85.83" y="147.96" pressure="0.91"/>
  </stroke>
  <stroke id="192" atlas="0" sx="748" sy="131" w="18" h="16" x="204" y="82" layer="0" colour="#CAC3B5" size="10.52">
    <point x="214.5" y="89.5" pressure="0.91"/>
    <point x="212.08" y="90.53" pressure="0.91"/>
  </stroke>
  <stroke id="193" atlas="0" sx="753" sy="166" w="18" h="15" x="265" y="172" layer="0" colour="#25211E" size="10.52">
    <point x="272.5" y="179.5" pressure="0.91"/>
    <point x="275.13" y="179.42" pressure="0.91"/>
  </stroke>
  <stroke id="194" atlas="0" sx="772" sy="166" w="18" h="15" x="37" y="208" layer="0" colour="#FE665B" size="10.52">
    <point x="44.5" y="215.5" pressure="0.91"/>
    <point x="47.13" y="215.43" pressure="0.91"/>
  </stroke>
  <stroke id="195" atlas="0" sx="1815" sy="166" w="15" h="15" x="66" y="0" layer="0" colour="#CEC5BE" size="10.52">
    <point x="73.5" y="7.5" pressure="0.91"/>
    <point x="73.45" y="4.87" pressure="0.91"/>
  </stroke>
  <stroke id="196" atlas="0" sx="1228" sy="57" w="15" h="18" x="184" y="48" layer="0" colour="#BDB2AD" size="10.52">
    <point x="191.5" y="55.5" pressure="0.91"/>
    <point x="191.47" y="58.13" pressure="0.91"/>
  </stroke>
  <stroke id="197" atlas="0" sx="663" sy="19" w="16" h="18" x="11" y="50" layer="0" colour="#060620" size="10.52">
    <point x="19.5" y="60.5" pressure="0.91"/>
    <point x="18.94" y="57.93" pressure="0.91"/>
  </stroke>
  <stroke id="198" atlas="0" sx="857" sy="76" w="18" h="17" x="78" y="75" layer="0" colour="#DBD3CE" size="10.52">
    <point x="88.5" y="82.5" pressure="0.91"/>
    <point x="86.26" y="83.88" pressure="0.91"/>
  </stroke>
  <stroke id="199" atlas="0" sx="198" sy="198" w="16" h="11" x="11" y="0" layer="0" colour="#2B1D31" size="10.52">
    <point x="19.5" y="0.5" pressure="0.91"/>
    <point x="19.1" y="3.1" pressure="0.91"/>
  </stroke>
  <stroke id="200" atlas="0" sx="767" sy="131" w="18" h="16" x="57" y="98" layer="0" colour="#CFCBCD" size="10.52">
    <point x="67.5" y="105.5" pressure="0.91"/>
    <point x="65.04" y="106.43" pressure="0.91"/>
  </stroke>
  <stroke id="201" atlas="0" sx="649" sy="95" w="17" h="17" x="72" y="158" layer="0" colour="#DF6C49" size="10.52">
    <point x="81.5" y="167.5" pressure="0.91"/>
    <point x="79.46" y="165.84" pressure="0.91"/>
  </stroke>
  <stroke id="202" atlas="0" sx="1244" sy="57" w="15" h="18" x="0" y="160" layer="0" colour="#8C2912" size="10.52">
    <point x="7.5" y="167.5" pressure="0.91"/>
    <point x="6.21" y="169.79" pressure="0.91"/>
  </stroke>
  <stroke id="203" atlas="0" sx="680" sy="19" w="16" h="18" x="262" y="159" layer="0" colour="#847E7B" size="10.52">
    <point x="269.5" y="166.5" pressure="0.91"/>
    <point x="270.61" y="168.89" pressure="0.91"/>
  </stroke>
  <stroke id="204" atlas="0" sx="288" sy="0" w="17" h="18" x="111" y="28" layer="0" colour="#8F8252" size="10.52">
    <point x="120.5" y="38.5" pressure="0.91"/>
    <point x="119.25" y="36.18" pressure="0.91"/>
  </stroke>
  <stroke id="205" atlas="0" sx="667" sy="95" w="17" h="17" x="95" y="168" layer="0" colour="#A02226" size="10.52">
    <point x="104.5" y="177.5" pressure="0.91"/>
    <point x="102.74" y="175.55" pressure="0.91"/>
  </stroke>
  <stroke id="206" atlas="0" sx="697" sy="19" w="16" h="18" x="27" y="23" layer="0" colour="#62595F" size="10.52">
    <point x="34.5" y="30.5" pressure="0.91"/>
    <point x="35.2" y="33.03" pressure="0.91"/>
  </stroke>
  <stroke id="207" atlas="0" sx="685" sy="95" w="17" h="17" x="172" y="48" layer="0" colour="#423E0E" size="10.52">
    <point x="179.5" y="55.5" pressure="0.91"/>
    <point x="181.55" y="57.15" pressure="0.91"/>
  </stroke>
  <stroke id="208" atlas="0" sx="306" sy="0" w="17" h="18" x="17" y="123" layer="0" colour="#BFA8A7" size="10.52">
    <point x="26.5" y="133.5" pressure="0.91"/>
    <point x="25.28" y="131.17" pressure="0.91"/>
  </stroke>
  <stroke id="209" atlas="0" sx="703" sy="95" w="17" h="17" x="151" y="46" layer="0" colour="#75533E" size="10.52">
    <point x="160.5" y="55.5" pressure="0.91"/>
    <point x="158.52" y="53.76" pressure="0.91"/>
  </stroke>
  <stroke id="210" atlas="0" sx="145" sy="211" w="16" h="8" x="300" y="0" layer="0" colour="#988E87" size="10.52">
    <point x="308.5" y="0.5" pressure="0.91"/>
    <point x="308.18" y="0.0" pressure="0.91"/>
  </stroke>
  <stroke id="211" atlas="0" sx="714" sy="19" w="16" h="18" x="235" y="12" layer="0" colour="#E4D6D3" size="10.52">
    <point x="242.5" y="22.5" pressure="0.91"/>
    <point x="243.12" y="19.94" pressure="0.91"/>
  </stroke>
  <stroke id="212" atlas="0" sx="791" sy="166" w="18" h="15" x="145" y="24" layer="0" colour="#8A8451" size="10.52">
    <point x="155.5" y="31.5" pressure="0.91"/>
    <point x="152.87" y="31.46" pressure="0.91"/>
  </stroke>
  <stroke id="213" atlas="0" sx="731" sy="19" w="16" h="18" x="239" y="190" layer="0" colour="#000000" size="10.52">
    <point x="246.5" y="200.5" pressure="0.91"/>
    <point x="246.88" y="197.9" pressure="0.91"/>
  </stroke>
  <stroke id="214" atlas="0" sx="1847" sy="166" w="14" h="15" x="306" y="208" layer="0" colour="#000000" size="10.52">
    <point x="313.5" y="215.5" pressure="0.91"/>
    <point x="316.13" y="215.5" pressure="0.91"/>
  </stroke>
  <stroke id="215" atlas="0" sx="748" sy="19" w="16" h="18" x="38" y="60" layer="0" colour="#C7BDB4" size="10.52">
    <point x="46.5" y="67.5" pressure="0.91"/>
    <point x="46.2" y="70.11" pressure="0.91"/>
  </stroke>
  <stroke id="216" atlas="0" sx="324" sy="0" w="17" h="18" x="67" y="136" layer="0" colour="#CE653A" size="10.52">
    <point x="76.5" y="146.5" pressure="0.91"/>
    <point x="75.16" y="144.24" pressure="0.91"/>
  </stroke>
  <stroke id="217" atlas="0" sx="786" sy="131" w="18" h="16" x="85" y="106" layer="0" colour="#373630" size="10.52">
    <point x="95.5" y="113.5" pressure="0.91"/>
    <point x="92.9" y="113.86" pressure="0.91"/>
  </stroke>
  <stroke id="218" atlas="0" sx="342" sy="0" w="17" h="18" x="228" y="6" layer="0" colour="#DACDCC" size="10.52">
    <point x="237.5" y="16.5" pressure="0.91"/>
    <point x="236.23" y="14.2" pressure="0.91"/>
  </stroke>
  <stroke id="219" atlas="0" sx="810" sy="166" w="18" h="15" x="150" y="166" layer="0" colour="#764B4B" size="10.52">
    <point x="157.5" y="173.5" pressure="0.91"/>
    <point x="160.13" y="173.48" pressure="0.91"/>
  </stroke>
  <stroke id="220" atlas="0" sx="1904" sy="166" w="11" h="15" x="309" y="181" layer="0" colour="#000000" size="10.52">
    <point x="316.5" y="188.5" pressure="0.91"/>
    <point x="319.13" y="188.5" pressure="0.91"/>
  </stroke>
  <stroke id="221" atlas="0" sx="721" sy="95" w="17" h="17" x="219" y="18" layer="0" colour="#E5DED3" size="10.52">
    <point x="226.5" y="25.5" pressure="0.91"/>
    <point x="228.66" y="27.0" pressure="0.91"/>
  </stroke>
  <stroke id="222" atlas="0" sx="1260" sy="57" w="15" h="18" x="43" y="218" layer="0" colour="#E96C46" size="10.52">
    <point x="50.5" y="228.5" pressure="0.91"/>
    <point x="50.45" y="225.87" pressure="0.91"/>
  </stroke>
  <stroke id="223" atlas="0" sx="765" sy="19" w="16" h="18" x="25" y="222" layer="0" colour="#DD5358" size="10.52">
    <point x="32.5" y="232.5" pressure="0.91"/>
    <point x="33.39" y="230.03" pressure="0.91"/>
  </stroke>
  <stroke id="224" atlas="0" sx="224" sy="183" w="16" h="13" x="91" y="227" layer="0" colour="#8564A0" size="10.52">
    <point x="98.5" y="237.5" pressure="0.91"/>
    <point x="99.13" y="234.95" pressure="0.91"/>
  </stroke>
  <stroke id="225" atlas="0" sx="782" sy="19" w="16" h="18" x="203" y="209" layer="0" colour="#823513" size="10.52">
    <point x="210.5" y="219.5" pressure="0.91"/>
    <point x="211.23" y="216.97" pressure="0.91"/>
  </stroke>
  <stroke id="226" atlas="0" sx="739" sy="95" w="17" h="17" x="301" y="86" layer="0" colour="#C2BCB9" size="10.52">
    <point x="310.5" y="95.5" pressure="0.91"/>
    <point x="308.72" y="93.57" pressure="0.91"/>
  </stroke>
  <stroke id="227" atlas="0" sx="805" sy="131" w="18" h="16" x="213" y="137" layer="0" colour="#E0DDE1" size="10.52">
    <point x="223.5" y="145.5" pressure="0.91"/>
    <point x="221.0" y="144.68" pressure="0.91"/>
  </stroke>
  <stroke id="228" atlas="0" sx="799" sy="19" w="16" h="18" x="210" y="163" layer="0" colour="#D2A2A1" size="10.52">
    <point x="217.5" y="170.5" pressure="0.91"/>
    <point x="218.2" y="173.03" pressure="0.91"/>
  </stroke>
  <stroke id="229" atlas="0" sx="824" sy="131" w="18" h="16" x="57" y="125" layer="0" colour="#E8C3A8" size="10.52">
    <point x="64.5" y="133.5" pressure="0.91"/>
    <point x="67.12" y="133.28" pressure="0.91"/>
  </stroke>
  <stroke id="230" atlas="0" sx="1276" sy="57" w="15" h="18" x="246" y="73" layer="0" colour="#777571" size="10.52">
    <point x="253.5" y="83.5" pressure="0.91"/>
    <point x="253.59" y="80.87" pressure="0.91"/>
  </stroke>
  <stroke id="231" atlas="0" sx="360" sy="0" w="17" h="18" x="133" y="132" layer="0" colour="#1E1211" size="10.52">
    <point x="140.5" y="142.5" pressure="0.91"/>
    <point x="141.75" y="140.18" pressure="0.91"/>
  </stroke>
  <stroke id="232" atlas="0" sx="829" sy="166" w="18" h="15" x="285" y="192" layer="0" colour="#000000" size="10.52">
    <point x="292.5" y="199.5" pressure="0.91"/>
    <point x="295.13" y="199.5" pressure="0.91"/>
  </stroke>
  <stroke id="233" atlas="0" sx="843" sy="131" w="18" h="16" x="101" y="20" layer="0" colour="#7F6F62" size="10.52">
    <point x="108.5" y="28.5" pressure="0.91"/>
    <point x="110.98" y="27.63" pressure="0.91"/>
  </stroke>
  <stroke id="234" atlas="0" sx="862" sy="131" w="18" h="16" x="260" y="214" layer="0" colour="#C8C5C4" size="10.52">
    <point x="270.5" y="222.5" pressure="0.91"/>
    <point x="268.06" y="221.52" pressure="0.91"/>
  </stroke>
  <stroke id="235" atlas="0" sx="816" sy="19" w="16" h="18" x="143" y="87" layer="0" colour="#D8BF98" size="10.52">
    <point x="151.5" y="94.5" pressure="0.91"/>
    <point x="150.44" y="96.91" pressure="0.91"/>
  </stroke>
  <stroke id="236" atlas="0" sx="378" sy="0" w="17" h="18" x="30" y="202" layer="0" colour="#D66947" size="10.52">
    <point x="39.5" y="209.5" pressure="0.91"/>
    <point x="38.09" y="211.72" pressure="0.91"/>
  </stroke>
  <stroke id="237" atlas="0" sx="1292" sy="57" w="15" h="18" x="69" y="150" layer="0" colour="#E0474D" size="10.52">
    <point x="76.5" y="160.5" pressure="0.91"/>
    <point x="76.51" y="157.87" pressure="0.91"/>
  </stroke>
  <stroke id="238" atlas="0" sx="833" sy="19" w="16" h="18" x="160" y="211" layer="0" colour="#DCAC92" size="10.52">
    <point x="168.5" y="221.5" pressure="0.91"/>
    <point x="167.71" y="218.99" pressure="0.91"/>
  </stroke>
  <stroke id="239" atlas="0" sx="396" sy="0" w="17" h="18" x="192" y="21" layer="0" colour="#CCC3BE" size="10.52">
    <point x="199.5" y="28.5" pressure="0.91"/>
    <point x="200.86" y="30.75" pressure="0.91"/>
  </stroke>
  <stroke id="240" atlas="0" sx="876" sy="76" w="18" h="17" x="129" y="63" layer="0" colour="#FFD6B7" size="10.52">
    <point x="136.5" y="72.5" pressure="0.91"/>
    <point x="138.72" y="71.1" pressure="0.91"/>
  </stroke>
  <stroke id="241" atlas="0" sx="850" sy="19" w="16" h="18" x="163" y="151" layer="0" colour="#645F5F" size="10.52">
    <point x="170.5" y="158.5" pressure="0.91"/>
    <point x="171.64" y="160.87" pressure="0.91"/>
  </stroke>
  <stroke id="242" atlas="0" sx="881" sy="131" w="18" h="16" x="9" y="75" layer="0" colour="#720C1A" size="10.52">
    <point x="19.5" y="82.5" pressure="0.91"/>
    <point x="16.88" y="82.72" pressure="0.91"/>
  </stroke>
  <stroke id="243" atlas="0" sx="900" sy="131" w="18" h="16" x="274" y="166" layer="0" colour="#2C2A28" size="10.52">
    <point x="281.5" y="174.5" pressure="0.91"/>
    <point x="284.09" y="174.05" pressure="0.91"/>
  </stroke>
  <stroke id="244" atlas="0" sx="109" sy="211" w="17" h="8" x="174" y="0" layer="0" colour="#B7B0AF" size="10.52">
    <point x="181.5" y="0.5" pressure="0.91"/>
    <point x="183.2" y="0.0" pressure="0.91"/>
  </stroke>
  <stroke id="245" atlas="0" sx="757" sy="95" w="17" h="17" x="95" y="159" layer="0" colour="#923337" size="10.52">
    <point x="104.5" y="168.5" pressure="0.91"/>
    <point x="102.47" y="166.83" pressure="0.91"/>
  </stroke>
  <stroke id="246" atlas="0" sx="848" sy="166" w="18" h="15" x="131" y="114" layer="0" colour="#18130C" size="10.52">
    <point x="138.5" y="121.5" pressure="0.91"/>
    <point x="141.13" y="121.57" pressure="0.91"/>
  </stroke>
  <stroke id="247" atlas="0" sx="919" sy="131" w="18" h="16" x="232" y="172" layer="0" colour="#473624" size="10.52">
    <point x="239.5" y="179.5" pressure="0.91"/>
    <point x="241.89" y="180.59" pressure="0.91"/>
  </stroke>
  <stroke id="248" atlas="0" sx="867" sy="166" w="18" h="15" x="16" y="142" layer="0" colour="#D0BCBA" size="10.52">
    <point x="26.5" y="149.5" pressure="0.91"/>
    <point x="23.87" y="149.53" pressure="0.91"/>
  </stroke>
  <stroke id="249" atlas="0" sx="414" sy="0" w="17" h="18" x="9" y="110" layer="0" colour="#A2948F" size="10.52">
    <point x="18.5" y="120.5" pressure="0.91"/>
    <point x="17.33" y="118.15" pressure="0.91"/>
  </stroke>
  <stroke id="250" atlas="0" sx="867" sy="19" w="16" h="18" x="273" y="79" layer="0" colour="#94918C" size="10.52">
    <point x="280.5" y="89.5" pressure="0.91"/>
    <point x="281.39" y="87.02" pressure="0.91"/>
  </stroke>
  <stroke id="251" atlas="0" sx="775" sy="95" w="17" h="17" x="279" y="213" layer="0" colour="#000000" size="10.52">
    <point x="288.5" y="222.5" pressure="0.91"/>
    <point x="286.42" y="220.89" pressure="0.91"/>
  </stroke>
  <stroke id="252" atlas="0" sx="793" sy="95" w="17" h="17" x="165" y="177" layer="0" colour="#921C13" size="10.52">
    <point x="174.5" y="184.5" pressure="0.91"/>
    <point x="172.34" y="185.99" pressure="0.91"/>
  </stroke>
  <stroke id="253" atlas="0" sx="884" sy="19" w="16" h="18" x="0" y="89" layer="0" colour="#AC9C9B" size="10.52">
    <point x="8.5" y="99.5" pressure="0.91"/>
    <point x="7.23" y="97.19" pressure="0.91"/>
  </stroke>
  <stroke id="254" atlas="0" sx="895" sy="76" w="18" h="17" x="189" y="15" layer="0" colour="#F5EDE3" size="10.52">
    <point x="199.5" y="22.5" pressure="0.91"/>
    <point x="197.3" y="23.94" pressure="0.91"/>
  </stroke>
  <stroke id="255" atlas="0" sx="901" sy="19" w="16" h="18" x="19" y="166" layer="0" colour="#9B4349" size="10.52">
    <point x="26.5" y="173.5" pressure="0.91"/>
    <point x="27.61" y="175.88" pressure="0.91"/>
  </stroke>
  <stroke id="256" atlas="0" sx="811" sy="95" w="17" h="17" x="100" y="191" layer="0" colour="#D5833D" size="10.52">
    <point x="109.5" y="200.5" pressure="0.91"/>
    <point x="107.5" y="198.8" pressure="0.91"/>
  </stroke>
  <stroke id="257" atlas="0" sx="432" sy="0" w="17" h="18" x="41" y="97" layer="0" colour="#71434D" size="10.52">
    <point x="48.5" y="104.5" pressure="0.91"/>
    <point x="49.94" y="106.7" pressure="0.91"/>
  </stroke>
  <stroke id="258" atlas="0" sx="829" sy="95" w="17" h="17" x="89" y="222" layer="0" colour="#9675AA" size="10.52">
    <point x="98.5" y="229.5" pressure="0.91"/>
    <point x="96.67" y="231.39" pressure="0.91"/>
  </stroke>
  <stroke id="259" atlas="0" sx="938" sy="131" w="18" h="16" x="157" y="166" layer="0" colour="#5D3337" size="10.52">
    <point x="164.5" y="174.5" pressure="0.91"/>
    <point x="166.98" y="173.62" pressure="0.91"/>
  </stroke>
  <stroke id="260" atlas="0" sx="957" sy="131" w="18" h="16" x="55" y="17" layer="0" colour="#AA9D99" size="10.52">
    <point x="62.5" y="24.5" pressure="0.91"/>
    <point x="65.08" y="25.02" pressure="0.91"/>
  </stroke>
  <stroke id="261" atlas="0" sx="1308" sy="57" w="15" h="18" x="249" y="63" layer="0" colour="#676357" size="10.52">
    <point x="256.5" y="73.5" pressure="0.91"/>
    <point x="256.47" y="70.87" pressure="0.91"/>
  </stroke>
  <stroke id="262" atlas="0" sx="918" sy="19" w="16" h="18" x="6" y="213" layer="0" colour="#A48C92" size="10.52">
    <point x="13.5" y="223.5" pressure="0.91"/>
    <point x="13.81" y="220.89" pressure="0.91"/>
  </stroke>
  <stroke id="263" atlas="0" sx="847" sy="95" w="17" h="17" x="273" y="109" layer="0" colour="#A19F95" size="10.52">
    <point x="280.5" y="116.5" pressure="0.91"/>
    <point x="282.45" y="118.27" pressure="0.91"/>
  </stroke>
  <stroke id="264" atlas="0" sx="935" sy="19" w="16" h="18" x="21" y="21" layer="0" colour="#160E34" size="10.52">
    <point x="28.5" y="28.5" pressure="0.91"/>
    <point x="28.78" y="31.12" pressure="0.91"/>
  </stroke>
  <stroke id="265" atlas="0" sx="976" sy="131" w="18" h="16" x="145" y="50" layer="0" colour="#DBAE9E" size="10.52">
    <point x="152.5" y="58.5" pressure="0.91"/>
    <point x="154.95" y="57.54" pressure="0.91"/>
  </stroke>
  <stroke id="266" atlas="0" sx="865" sy="95" w="17" h="17" x="193" y="223" layer="0" colour="#3E242A" size="10.52">
    <point x="200.5" y="233.5" pressure="0.91"/>
    <point x="201.96" y="231.31" pressure="0.91"/>
  </stroke>
  <stroke id="267" atlas="0" sx="952" sy="19" w="16" h="18" x="194" y="158" layer="0" colour="#D6994E" size="10.52">
    <point x="201.5" y="165.5" pressure="0.91"/>
    <point x="202.5" y="167.93" pressure="0.91"/>
  </stroke>
  <stroke id="268" atlas="0" sx="969" sy="19" w="16" h="18" x="49" y="96" layer="0" colour="#9D9896" size="10.52">
    <point x="56.5" y="103.5" pressure="0.91"/>
    <point x="56.97" y="106.09" pressure="0.91"/>
  </stroke>
  <stroke id="269" atlas="0" sx="986" sy="19" w="16" h="18" x="20" y="66" layer="0" colour="#946870" size="10.52">
    <point x="27.5" y="73.5" pressure="0.91"/>
    <point x="27.88" y="76.1" pressure="0.91"/>
  </stroke>
  <stroke id="270" atlas="0" sx="450" sy="0" w="17" h="18" x="283" y="69" layer="0" colour="#D2CFC9" size="10.52">
    <point x="292.5" y="79.5" pressure="0.91"/>
    <point x="291.33" y="77.15" pressure="0.91"/>
  </stroke>
  <stroke id="271" atlas="0" sx="1324" sy="57" w="15" h="18" x="305" y="147" layer="0" colour="#979189" size="10.52">
    <point x="312.5" y="157.5" pressure="0.91"/>
    <point x="312.66" y="154.87" pressure="0.91"/>
  </stroke>
  <stroke id="272" atlas="0" sx="914" sy="76" w="18" h="17" x="38" y="138" layer="0" colour="#BE5F37" size="10.52">
    <point x="48.5" y="145.5" pressure="0.91"/>
    <point x="46.19" y="146.76" pressure="0.91"/>
  </stroke>
  <stroke id="273" atlas="0" sx="995" sy="131" w="18" h="16" x="218" y="69" layer="0" colour="#D6CEC3" size="10.52">
    <point x="228.5" y="77.5" pressure="0.91"/>
    <point x="225.92" y="77.0" pressure="0.91"/>
  </stroke>
  <stroke id="274" atlas="0" sx="468" sy="0" w="17" h="18" x="21" y="181" layer="0" colour="#E5695C" size="10.52">
    <point x="30.5" y="191.5" pressure="0.91"/>
    <point x="29.22" y="189.2" pressure="0.91"/>
  </stroke>
  <stroke id="275" atlas="0" sx="933" sy="76" w="18" h="17" x="229" y="111" layer="0" colour="#D4D1D9" size="10.52">
    <point x="239.5" y="120.5" pressure="0.91"/>
    <point x="237.16" y="119.3" pressure="0.91"/>
  </stroke>
  <stroke id="276" atlas="0" sx="1340" sy="57" w="15" h="18" x="4" y="48" layer="0" colour="#2C164F" size="10.52">
    <point x="11.5" y="58.5" pressure="0.91"/>
    <point x="11.34" y="55.87" pressure="0.91"/>
  </stroke>
  <stroke id="277" atlas="0" sx="1003" sy="19" w="16" h="18" x="26" y="66" layer="0" colour="#C6AEAF" size="10.52">
    <point x="33.5" y="73.5" pressure="0.91"/>
    <point x="34.06" y="76.07" pressure="0.91"/>
  </stroke>
  <stroke id="278" atlas="0" sx="486" sy="0" w="17" h="18" x="255" y="64" layer="0" colour="#522C04" size="10.52">
    <point x="262.5" y="71.5" pressure="0.91"/>
    <point x="263.85" y="73.76" pressure="0.91"/>
  </stroke>
  <stroke id="279" atlas="0" sx="402" sy="183" w="17" h="12" x="127" y="0" layer="0" colour="#B0A9A5" size="10.52">
    <point x="134.5" y="4.5" pressure="0.91"/>
    <point x="136.65" y="2.99" pressure="0.91"/>
  </stroke>
  <stroke id="280" atlas="0" sx="504" sy="0" w="17" h="18" x="49" y="209" layer="0" colour="#BC603A" size="10.52">
    <point x="56.5" y="219.5" pressure="0.91"/>
    <point x="57.72" y="217.17" pressure="0.91"/>
  </stroke>
  <stroke id="281" atlas="0" sx="1020" sy="19" w="16" h="18" x="271" y="63" layer="0" colour="#989797" size="10.52">
    <point x="278.5" y="73.5" pressure="0.91"/>
    <point x="279.11" y="70.94" pressure="0.91"/>
  </stroke>
  <stroke id="282" atlas="0" sx="1037" sy="19" w="16" h="18" x="79" y="163" layer="0" colour="#E64F4A" size="10.52">
    <point x="87.5" y="173.5" pressure="0.91"/>
    <point x="86.94" y="170.93" pressure="0.91"/>
  </stroke>
  <stroke id="283" atlas="0" sx="883" sy="95" w="17" h="17" x="61" y="189" layer="0" colour="#FFA260" size="10.52">
    <point x="68.5" y="198.5" pressure="0.91"/>
    <point x="70.09" y="196.41" pressure="0.91"/>
  </stroke>
  <stroke id="284" atlas="0" sx="522" sy="0" w="17" h="18" x="205" y="115" layer="0" colour="#F2EAE6" size="10.52">
    <point x="214.5" y="125.5" pressure="0.91"/>
    <point x="213.32" y="123.15" pressure="0.91"/>
  </stroke>
  <stroke id="285" atlas="0" sx="901" sy="95" w="17" h="17" x="179" y="72" layer="0" colour="#BEB1AE" size="10.52">
    <point x="188.5" y="81.5" pressure="0.91"/>
    <point x="186.95" y="79.37" pressure="0.91"/>
  </stroke>
  <stroke id="286" atlas="0" sx="1356" sy="57" w="15" h="18" x="159" y="67" layer="0" colour="#83574B" size="10.52">
    <point x="166.5" y="77.5" pressure="0.91"/>
    <point x="166.62" y="74.87" pressure="0.91"/>
  </stroke>
  <stroke id="287" atlas="0" sx="454" sy="183" w="16" h="12" x="4" y="228" layer="0" colour="#C2A59F" size="10.52">
    <point x="11.5" y="238.5" pressure="0.91"/>
    <point x="11.68" y="235.88" pressure="0.91"/>
  </stroke>
  <stroke id="288" atlas="0" sx="1054" sy="19" w="16" h="18" x="226" y="108" layer="0" colour="#F6EFEE" size="10.52">
    <point x="234.5" y="115.5" pressure="0.91"/>
    <point x="233.46" y="117.91" pressure="0.91"/>
  </stroke>
  <stroke id="289" atlas="0" sx="919" sy="95" w="17" h="17" x="197" y="46" layer="0" colour="#D0C2C0" size="10.52">
    <point x="204.5" y="53.5" pressure="0.91"/>
    <point x="206.0" y="55.66" pressure="0.91"/>
  </stroke>
  <stroke id="290" atlas="0" sx="397" sy="76" w="13" h="18" x="0" y="49" layer="0" colour="#382874" size="10.52">
    <point x="5.5" y="59.5" pressure="0.91"/>
    <point x="4.34" y="57.14" pressure="0.91"/>
  </stroke>
  <stroke id="291" atlas="0" sx="1372" sy="57" w="15" h="18" x="278" y="61" layer="0" colour="#C1BFB7" size="10.52">
    <point x="285.5" y="68.5" pressure="0.91"/>
    <point x="285.58" y="71.13" pressure="0.91"/>
  </stroke>
  <stroke id="292" atlas="0" sx="1071" sy="19" w="16" h="18" x="150" y="79" layer="0" colour="#C7B688" size="10.52">
    <point x="158.5" y="89.5" pressure="0.91"/>
    <point x="158.09" y="86.9" pressure="0.91"/>
  </stroke>
  <stroke id="293" atlas="0" sx="540" sy="0" w="17" h="18" x="289" y="146" layer="0" colour="#AEA09F" size="10.52">
    <point x="296.5" y="156.5" pressure="0.91"/>
    <point x="297.71" y="154.16" pressure="0.91"/>
  </stroke>
  <stroke id="294" atlas="0" sx="1088" sy="19" w="16" h="18" x="208" y="143" layer="0" colour="#E0E1E4" size="10.52">
    <point x="215.5" y="153.5" pressure="0.91"/>
    <point x="216.25" y="150.98" pressure="0.91"/>
  </stroke>
  <stroke id="295" atlas="0" sx="1105" sy="19" w="16" h="18" x="129" y="88" layer="0" colour="#D1B29C" size="10.52">
    <point x="137.5" y="98.5" pressure="0.91"/>
    <point x="136.87" y="95.95" pressure="0.91"/>
  </stroke>
  <stroke id="296" atlas="0" sx="937" sy="95" w="17" h="17" x="30" y="61" layer="0" colour="#B0AAA0" size="10.52">
    <point x="39.5" y="70.5" pressure="0.91"/>
    <point x="37.77" y="68.52" pressure="0.91"/>
  </stroke>
  <stroke id="297" atlas="0" sx="1014" sy="131" w="18" h="16" x="150" y="94" layer="0" colour="#7D6753" size="10.52">
    <point x="157.5" y="101.5" pressure="0.91"/>
    <point x="160.02" y="102.24" pressure="0.91"/>
  </stroke>
  <stroke id="298" atlas="0" sx="1033" sy="131" w="18" h="16" x="155" y="176" layer="0" colour="#190505" size="10.52">
    <point x="165.5" y="183.5" pressure="0.91"/>
    <point x="162.95" y="184.13" pressure="0.91"/>
  </stroke>
  <stroke id="299" atlas="0" sx="1122" sy="19" w="16" h="18" x="223" y="39" layer="0" colour="#BCB4AB" size="10.52">
    <point x="230.5" y="46.5" pressure="0.91"/>
    <point x="231.2" y="49.03" pressure="0.91"/>
  </stroke>
  <stroke id="300" atlas="0" sx="280" sy="166" w="16" h="16" x="236" y="0" layer="0" colour="#B8AEAA" size="10.52">
    <point x="244.5" y="8.5" pressure="0.91"/>
    <point x="243.41" y="6.11" pressure="0.91"/>
  </stroke>
  <stroke id="301" atlas="0" sx="955" sy="95" w="17" h="17" x="290" y="221" layer="0" colour="#000000" size="10.52">
    <point x="299.5" y="230.5" pressure="0.91"/>
    <point x="297.55" y="228.74" pressure="0.91"/>
  </stroke>
  <stroke id="302" atlas="0" sx="973" sy="95" w="17" h="17" x="120" y="199" layer="0" colour="#CA753A" size="10.52">
    <point x="129.5" y="208.5" pressure="0.91"/>
    <point x="127.74" y="206.55" pressure="0.91"/>
  </stroke>
  <stroke id="303" atlas="0" sx="1139" sy="19" w="16" h="18" x="163" y="218" layer="0" colour="#987348" size="10.52">
    <point x="171.5" y="228.5" pressure="0.91"/>
    <point x="171.33" y="225.88" pressure="0.91"/>
  </stroke>
  <stroke id="304" atlas="0" sx="558" sy="0" w="17" h="18" x="9" y="66" layer="0" colour="#08030E" size="10.52">
    <point x="18.5" y="76.5" pressure="0.91"/>
    <point x="17.19" y="74.22" pressure="0.91"/>
  </stroke>
  <stroke id="305" atlas="0" sx="991" sy="95" w="17" h="17" x="90" y="22" layer="0" colour="#B3AFA2" size="10.52">
    <point x="97.5" y="31.5" pressure="0.91"/>
    <point x="99.64" y="29.97" pressure="0.91"/>
  </stroke>
  <stroke id="306" atlas="0" sx="1009" sy="95" w="17" h="17" x="11" y="159" layer="0" colour="#5B1319" size="10.52">
    <point x="18.5" y="166.5" pressure="0.91"/>
    <point x="20.04" y="168.63" pressure="0.91"/>
  </stroke>
  <stroke id="307" atlas="0" sx="886" sy="166" w="18" h="15" x="274" y="189" layer="0" colour="#000000" size="10.52">
    <point x="281.5" y="196.5" pressure="0.91"/>
    <point x="284.13" y="196.5" pressure="0.91"/>
  </stroke>
  <stroke id="308" atlas="0" sx="1052" sy="131" w="18" h="16" x="178" y="213" layer="0" colour="#B8ADBF" size="10.52">
    <point x="188.5" y="220.5" pressure="0.91"/>
    <point x="185.91" y="220.93" pressure="0.91"/>
  </stroke>
  <stroke id="309" atlas="0" sx="505" sy="76" w="11" h="18" x="309" y="14" layer="0" colour="#837C7B" size="10.52">
    <point x="318.5" y="24.5" pressure="0.91"/>
    <point x="317.2" y="22.21" pressure="0.91"/>
  </stroke>
  <stroke id="310" atlas="0" sx="952" sy="76" w="18" h="17" x="147" y="114" layer="0" colour="#1B0916" size="10.52">
    <point x="154.5" y="123.5" pressure="0.91"/>
    <point x="156.83" y="122.27" pressure="0.91"/>
  </stroke>
  <stroke id="311" atlas="0" sx="1156" sy="19" w="16" h="18" x="228" y="183" layer="0" colour="#010102" size="10.52">
    <point x="235.5" y="193.5" pressure="0.91"/>
    <point x="235.92" y="190.9" pressure="0.91"/>
  </stroke>
  <stroke id="312" atlas="0" sx="971" sy="76" w="18" h="17" x="51" y="57" layer="0" colour="#AAA09D" size="10.52">
    <point x="61.5" y="64.5" pressure="0.91"/>
    <point x="59.26" y="65.87" pressure="0.91"/>
  </stroke>
  <stroke id="313" atlas="0" sx="1071" sy="131" w="18" h="16" x="196" y="64" layer="0" colour="#B9A9A7" size="10.52">
    <point x="206.5" y="72.5" pressure="0.91"/>
    <point x="203.89" y="72.2" pressure="0.91"/>
  </stroke>
  <stroke id="314" atlas="0" sx="1173" sy="19" w="16" h="18" x="11" y="124" layer="0" colour="#A79A93" size="10.52">
    <point x="19.5" y="131.5" pressure="0.91"/>
    <point x="19.19" y="134.11" pressure="0.91"/>
  </stroke>
  <stroke id="315" atlas="0" sx="63" sy="131" w="9" h="17" x="0" y="88" layer="0" colour="#6F669D" size="10.52">
    <point x="1.5" y="95.5" pressure="0.91"/>
    <point x="0.0" y="97.0" pressure="0.91"/>
  </stroke>
  <stroke id="316" atlas="0" sx="905" sy="166" w="18" h="15" x="141" y="167" layer="0" colour="#362225" size="10.52">
    <point x="148.5" y="174.5" pressure="0.91"/>
    <point x="151.13" y="174.38" pressure="0.91"/>
  </stroke>
  <stroke id="317" atlas="0" sx="1190" sy="19" w="16" h="18" x="108" y="60" layer="0" colour="#DBC29C" size="10.52">
    <point x="116.5" y="67.5" pressure="0.91"/>
    <point x="115.58" y="69.96" pressure="0.91"/>
  </stroke>
  <stroke id="318" atlas="0" sx="1207" sy="19" w="16" h="18" x="23" y="98" layer="0" colour="#840B40" size="10.52">
    <point x="30.5" y="105.5" pressure="0.91"/>
    <point x="30.71" y="108.12" pressure="0.91"/>
  </stroke>
  <stroke id="319" atlas="0" sx="1090" sy="131" w="18" h="16" x="95" y="142" layer="0" colour="#615356" size="10.52">
    <point x="102.5" y="149.5" pressure="0.91"/>
    <point x="104.92" y="150.53" pressure="0.91"/>
  </stroke>
  <stroke id="320" atlas="0" sx="1224" sy="19" w="16" h="18" x="280" y="107" layer="0" colour="#C8C6B8" size="10.52">
    <point x="287.5" y="114.5" pressure="0.91"/>
    <point x="287.97" y="117.09" pressure="0.91"/>
  </stroke>
  <stroke id="321" atlas="0" sx="990" sy="76" w="18" h="17" x="44" y="195" layer="0" colour="#FE4F3B" size="10.52">
    <point x="54.5" y="204.5" pressure="0.91"/>
    <point x="52.16" y="203.3" pressure="0.91"/>
  </stroke>
  <stroke id="322" atlas="0" sx="1109" sy="131" w="18" h="16" x="230" y="24" layer="0" colour="#DFD8D8" size="10.52">
    <point x="240.5" y="32.5" pressure="0.91"/>
    <point x="237.9" y="32.12" pressure="0.91"/>
  </stroke>
  <stroke id="323" atlas="0" sx="1241" sy="19" w="16" h="18" x="203" y="21" layer="0" colour="#CAC0BB" size="10.52">
    <point x="211.5" y="31.5" pressure="0.91"/>
    <point x="210.99" y="28.92" pressure="0.91"/>
  </stroke>
  <stroke id="324" atlas="0" sx="1027" sy="95" w="17" h="17" x="86" y="67" layer="0" colour="#B4AAA9" size="10.52">
    <point x="95.5" y="74.5" pressure="0.91"/>
    <point x="93.92" y="76.6" pressure="0.91"/>
  </stroke>
  <stroke id="325" atlas="0" sx="1045" sy="95" w="17" h="17" x="219" y="31" layer="0" colour="#D1BFBB" size="10.52">
    <point x="226.5" y="38.5" pressure="0.91"/>
    <point x="228.54" y="40.16" pressure="0.91"/>
  </stroke>
  <stroke id="326" atlas="0" sx="1128" sy="131" w="18" h="16" x="206" y="68" layer="0" colour="#A7A298" size="10.52">
    <point x="216.5" y="76.5" pressure="0.91"/>
    <point x="213.97" y="75.8" pressure="0.91"/>
  </stroke>
  <stroke id="327" atlas="0" sx="1258" sy="19" w="16" h="18" x="288" y="42" layer="0" colour="#BEBCBF" size="10.52">
    <point x="296.5" y="52.5" pressure="0.91"/>
    <point x="295.34" y="50.14" pressure="0.91"/>
  </stroke>
  <stroke id="328" atlas="0" sx="1147" sy="131" w="18" h="16" x="113" y="175" layer="0" colour="#894320" size="10.52">
    <point x="123.5" y="183.5" pressure="0.91"/>
    <point x="121.12" y="182.38" pressure="0.91"/>
  </stroke>
  <stroke id="329" atlas="0" sx="475" sy="166" w="10" h="16" x="0" y="177" layer="0" colour="#B22D40" size="10.52">
    <point x="2.5" y="185.5" pressure="0.91"/>
    <point x="0.04" y="184.58" pressure="0.91"/>
  </stroke>
  <stroke id="330" atlas="0" sx="1275" sy="19" w="16" h="18" x="51" y="168" layer="0" colour="#E5525A" size="10.52">
    <point x="59.5" y="175.5" pressure="0.91"/>
    <point x="58.71" y="178.01" pressure="0.91"/>
  </stroke>
  <stroke id="331" atlas="0" sx="1292" sy="19" w="16" h="18" x="131" y="213" layer="0" colour="#E45A36" size="10.52">
    <point x="138.5" y="223.5" pressure="0.91"/>
    <point x="138.72" y="220.88" pressure="0.91"/>
  </stroke>
  <stroke id="332" atlas="0" sx="1009" sy="76" w="18" h="17" x="110" y="154" layer="0" colour="#3C2F2D" size="10.52">
    <point x="117.5" y="161.5" pressure="0.91"/>
    <point x="119.76" y="162.84" pressure="0.91"/>
  </stroke>
  <stroke id="333" atlas="0" sx="1063" sy="95" w="17" h="17" x="300" y="40" layer="0" colour="#B1B0B3" size="10.52">
    <point x="309.5" y="49.5" pressure="0.91"/>
    <point x="307.37" y="47.95" pressure="0.91"/>
  </stroke>
  <stroke id="334" atlas="0" sx="1309" sy="19" w="16" h="18" x="213" y="1" layer="0" colour="#DDD3D1" size="10.52">
    <point x="220.5" y="8.5" pressure="0.91"/>
    <point x="220.93" y="11.09" pressure="0.91"/>
  </stroke>
  <stroke id="335" atlas="0" sx="1081" sy="95" w="17" h="17" x="170" y="12" layer="0" colour="#ABA49C" size="10.52">
    <point x="177.5" y="19.5" pressure="0.91"/>
    <point x="179.48" y="21.23" pressure="0.91"/>
  </stroke>
  <stroke id="336" atlas="0" sx="1326" sy="19" w="16" h="18" x="59" y="214" layer="0" colour="#FA653A" size="10.52">
    <point x="67.5" y="224.5" pressure="0.91"/>
    <point x="67.26" y="221.88" pressure="0.91"/>
  </stroke>
  <stroke id="337" atlas="0" sx="1388" sy="57" w="15" h="18" x="242" y="113" layer="0" colour="#AFACAE" size="10.52">
    <point x="249.5" y="123.5" pressure="0.91"/>
    <point x="249.44" y="120.87" pressure="0.91"/>
  </stroke>
  <stroke id="338" atlas="0" sx="1404" sy="57" w="15" h="18" x="184" y="152" layer="0" colour="#875336" size="10.52">
    <point x="191.5" y="159.5" pressure="0.91"/>
    <point x="191.59" y="162.13" pressure="0.91"/>
  </stroke>
  <stroke id="339" atlas="0" sx="1166" sy="131" w="18" h="16" x="12" y="46" layer="0" colour="#000000" size="10.52">
    <point x="19.5" y="54.5" pressure="0.91"/>
    <point x="22.01" y="53.71" pressure="0.91"/>
  </stroke>
  <stroke id="340" atlas="0" sx="1343" sy="19" w="16" h="18" x="21" y="192" layer="0" colour="#BF4737" size="10.52">
    <point x="28.5" y="202.5" pressure="0.91"/>
    <point x="29.29" y="199.99" pressure="0.91"/>
  </stroke>
  <stroke id="341" atlas="0" sx="924" sy="166" w="18" h="15" x="298" y="206" layer="0" colour="#020202" size="10.52">
    <point x="305.5" y="213.5" pressure="0.91"/>
    <point x="308.13" y="213.5" pressure="0.91"/>
  </stroke>
  <stroke id="342" atlas="0" sx="1185" sy="131" w="18" h="16" x="169" y="170" layer="0" colour="#7B1E10" size="10.52">
    <point x="179.5" y="177.5" pressure="0.91"/>
    <point x="177.11" y="178.6" pressure="0.91"/>
  </stroke>
  <stroke id="343" atlas="0" sx="1360" sy="19" w="16" h="18" x="279" y="122" layer="0" colour="#BAB4A8" size="10.52">
    <point x="286.5" y="129.5" pressure="0.91"/>
    <point x="286.7" y="132.12" pressure="0.91"/>
  </stroke>
  <stroke id="344" atlas="0" sx="1377" sy="19" w="16" h="18" x="234" y="43" layer="0" colour="#9F9DA0" size="10.52">
    <point x="242.5" y="53.5" pressure="0.91"/>
    <point x="241.51" y="51.06" pressure="0.91"/>
  </stroke>
  <stroke id="345" atlas="0" sx="1099" sy="95" w="17" h="17" x="23" y="58" layer="0" colour="#87797E" size="10.52">
    <point x="32.5" y="65.5" pressure="0.91"/>
    <point x="30.78" y="67.49" pressure="0.91"/>
  </stroke>
  <stroke id="346" atlas="0" sx="1420" sy="57" w="15" h="18" x="1" y="207" layer="0" colour="#BAABB5" size="10.52">
    <point x="8.5" y="217.5" pressure="0.91"/>
    <point x="8.42" y="214.87" pressure="0.91"/>
  </stroke>
  <stroke id="347" atlas="0" sx="1117" sy="95" w="17" h="17" x="63" y="44" layer="0" colour="#B9ACA7" size="10.52">
    <point x="72.5" y="51.5" pressure="0.91"/>
    <point x="70.5" y="53.21" pressure="0.91"/>
  </stroke>
  <stroke id="348" atlas="0" sx="1204" sy="131" w="18" h="16" x="180" y="14" layer="0" colour="#C6BBB9" size="10.52">
    <point x="190.5" y="22.5" pressure="0.91"/>
    <point x="187.94" y="21.88" pressure="0.91"/>
  </stroke>
  <stroke id="349" atlas="0" sx="1394" sy="19" w="16" h="18" x="139" y="21" layer="0" colour="#82774E" size="10.52">
    <point x="147.5" y="31.5" pressure="0.91"/>
    <point x="146.65" y="29.01" pressure="0.91"/>
  </stroke>
  <stroke id="350" atlas="0" sx="943" sy="166" w="18" h="15" x="199" y="0" layer="0" colour="#ECE1DC" size="10.52">
    <point x="206.5" y="6.5" pressure="0.91"/>
    <point x="209.1" y="6.91" pressure="0.91"/>
  </stroke>
  <stroke id="351" atlas="0" sx="1135" sy="95" w="17" h="17" x="41" y="53" layer="0" colour="#C8BAB5" size="10.52">
    <point x="50.5" y="60.5" pressure="0.91"/>
    <point x="48.66" y="62.38" pressure="0.91"/>
  </stroke>
  <stroke id="352" atlas="0" sx="1411" sy="19" w="16" h="18" x="70" y="17" layer="0" colour="#DDD8CA" size="10.52">
    <point x="77.5" y="24.5" pressure="0.91"/>
    <point x="78.23" y="27.03" pressure="0.91"/>
  </stroke>
  <stroke id="353" atlas="0" sx="1428" sy="19" w="16" h="18" x="126" y="10" layer="0" colour="#A09860" size="10.52">
    <point x="134.5" y="17.5" pressure="0.91"/>
    <point x="134.24" y="20.12" pressure="0.91"/>
  </stroke>
  <stroke id="354" atlas="0" sx="1223" sy="131" w="18" h="16" x="286" y="15" layer="0" colour="#B3ADA7" size="10.52">
    <point x="296.5" y="23.5" pressure="0.91"/>
    <point x="293.97" y="22.78" pressure="0.91"/>
  </stroke>
  <stroke id="355" atlas="0" sx="1153" sy="95" w="17" h="17" x="190" y="85" layer="0" colour="#FDEFE9" size="10.52">
    <point x="199.5" y="94.5" pressure="0.91"/>
    <point x="197.88" y="92.43" pressure="0.91"/>
  </stroke>
  <stroke id="356" atlas="0" sx="576" sy="0" w="17" h="18" x="284" y="97" layer="0" colour="#F3F0DF" size="10.52">
    <point x="291.5" y="107.5" pressure="0.91"/>
    <point x="292.81" y="105.22" pressure="0.91"/>
  </stroke>
  <stroke id="357" atlas="0" sx="594" sy="0" w="17" h="18" x="136" y="220" layer="0" colour="#CA7D17" size="10.52">
    <point x="143.5" y="227.5" pressure="0.91"/>
    <point x="144.86" y="229.75" pressure="0.91"/>
  </stroke>
  <stroke id="358" atlas="0" sx="1171" sy="95" w="17" h="17" x="141" y="94" layer="0" colour="#9D746B" size="10.52">
    <point x="148.5" y="103.5" pressure="0.91"/>
    <point x="150.29" y="101.57" pressure="0.91"/>
  </stroke>
  <stroke id="359" atlas="0" sx="1189" sy="95" w="17" h="17" x="226" y="117" layer="0" colour="#E5E1E9" size="10.52">
    <point x="235.5" y="124.5" pressure="0.91"/>
    <point x="233.75" y="126.46" pressure="0.91"/>
  </stroke>
  <stroke id="360" atlas="0" sx="1445" sy="19" w="16" h="18" x="137" y="85" layer="0" colour="#E8B1A1" size="10.52">
    <point x="145.5" y="95.5" pressure="0.91"/>
    <point x="145.12" y="92.9" pressure="0.91"/>
  </stroke>
  <stroke id="361" atlas="0" sx="1242" sy="131" w="18" h="16" x="177" y="80" layer="0" colour="#C9C1BA" size="10.52">
    <point x="187.5" y="88.5" pressure="0.91"/>
    <point x="185.07" y="87.5" pressure="0.91"/>
  </stroke>
  <stroke id="362" atlas="0" sx="1261" sy="131" w="18" h="16" x="54" y="82" layer="0" colour="#D2CCC2" size="10.52">
    <point x="64.5" y="90.5" pressure="0.91"/>
    <point x="62.07" y="89.5" pressure="0.91"/>
  </stroke>
  <stroke id="363" atlas="0" sx="1462" sy="19" w="16" h="18" x="280" y="138" layer="0" colour="#9F9792" size="10.52">
    <point x="287.5" y="145.5" pressure="0.91"/>
    <point x="288.0" y="148.08" pressure="0.91"/>
  </stroke>
  <stroke id="364" atlas="0" sx="1436" sy="57" w="15" h="18" x="279" y="82" layer="0" colour="#CAC7BA" size="10.52">
    <point x="286.5" y="89.5" pressure="0.91"/>
    <point x="286.39" y="92.13" pressure="0.91"/>
  </stroke>
  <stroke id="365" atlas="0" sx="1479" sy="19" w="16" h="18" x="303" y="16" layer="0" colour="#7A7776" size="10.52">
    <point x="311.5" y="26.5" pressure="0.91"/>
    <point x="310.96" y="23.93" pressure="0.91"/>
  </stroke>
  <stroke id="366" atlas="0" sx="612" sy="0" w="17" h="18" x="199" y="91" layer="0" colour="#F1E5DD" size="10.52">
    <point x="206.5" y="98.5" pressure="0.91"/>
    <point x="207.86" y="100.75" pressure="0.91"/>
  </stroke>
  <stroke id="367" atlas="0" sx="630" sy="0" w="17" h="18" x="101" y="175" layer="0" colour="#DF484F" size="10.52">
    <point x="110.5" y="185.5" pressure="0.91"/>
    <point x="109.06" y="183.3" pressure="0.91"/>
  </stroke>
  <stroke id="368" atlas="0" sx="1452" sy="57" w="15" h="18" x="152" y="66" layer="0" colour="#B7A085" size="10.52">
    <point x="159.5" y="76.5" pressure="0.91"/>
    <point x="159.66" y="73.88" pressure="0.91"/>
  </stroke>
  <stroke id="369" atlas="0" sx="1496" sy="19" w="16" h="18" x="225" y="91" layer="0" colour="#D7CAC5" size="10.52">
    <point x="232.5" y="98.5" pressure="0.91"/>
    <point x="232.82" y="101.11" pressure="0.91"/>
  </stroke>
  <stroke id="370" atlas="0" sx="403" sy="166" w="11" h="16" x="309" y="6" layer="0" colour="#A59B97" size="10.52">
    <point x="319.5" y="14.5" pressure="0.91"/>
    <point x="317.0" y="13.7" pressure="0.91"/>
  </stroke>
  <stroke id="371" atlas="0" sx="1280" sy="131" w="18" h="16" x="148" y="0" layer="0" colour="#C1BCB9" size="10.52">
    <point x="155.5" y="7.5" pressure="0.91"/>
    <point x="157.99" y="8.34" pressure="0.91"/>
  </stroke>
  <stroke id="372" atlas="0" sx="376" sy="166" w="13" h="16" x="0" y="10" layer="0" colour="#3E2B74" size="10.52">
    <point x="2.5" y="18.5" pressure="0.91"/>
    <point x="5.05" y="17.87" pressure="0.91"/>
  </stroke>
  <stroke id="373" atlas="0" sx="1028" sy="76" w="18" h="17" x="264" y="217" layer="0" colour="#F0EFEE" size="10.52">
    <point x="274.5" y="226.5" pressure="0.91"/>
    <point x="272.24" y="225.16" pressure="0.91"/>
  </stroke>
  <stroke id="374" atlas="0" sx="1207" sy="95" w="17" h="17" x="217" y="77" layer="0" colour="#D4C8C0" size="10.52">
    <point x="226.5" y="86.5" pressure="0.91"/>
    <point x="224.82" y="84.48" pressure="0.91"/>
  </stroke>
  <stroke id="375" atlas="0" sx="1299" sy="131" w="18" h="16" x="273" y="158" layer="0" colour="#5E5A4D" size="10.52">
    <point x="280.5" y="166.5" pressure="0.91"/>
    <point x="283.11" y="166.15" pressure="0.91"/>
  </stroke>
  <stroke id="376" atlas="0" sx="127" sy="211" w="17" h="8" x="132" y="0" layer="0" colour="#A8A19F" size="10.52">
    <point x="141.5" y="0.5" pressure="0.91"/>
    <point x="140.31" y="0.0" pressure="0.91"/>
  </stroke>
  <stroke id="377" atlas="0" sx="1318" sy="131" w="18" h="16" x="253" y="39" layer="0" colour="#834A18" size="10.52">
    <point x="260.5" y="47.5" pressure="0.91"/>
    <point x="262.88" y="46.38" pressure="0.91"/>
  </stroke>
  <stroke id="378" atlas="0" sx="1513" sy="19" w="16" h="18" x="35" y="117" layer="0" colour="#8A103F" size="10.52">
    <point x="42.5" y="124.5" pressure="0.91"/>
    <point x="42.96" y="127.09" pressure="0.91"/>
  </stroke>
  <stroke id="379" atlas="0" sx="1337" sy="131" w="18" h="16" x="197" y="40" layer="0" colour="#BEB3B0" size="10.52">
    <point x="204.5" y="47.5" pressure="0.91"/>
    <point x="207.12" y="47.75" pressure="0.91"/>
  </stroke>
  <stroke id="380" atlas="0" sx="1530" sy="19" w="16" h="18" x="222" y="157" layer="0" colour="#897B77" size="10.52">
    <point x="230.5" y="167.5" pressure="0.91"/>
    <point x="229.7" y="165.0" pressure="0.91"/>
  </stroke>
  <stroke id="381" atlas="0" sx="1547" sy="19" w="16" h="18" x="108" y="53" layer="0" colour="#8F835E" size="10.52">
    <point x="116.5" y="60.5" pressure="0.91"/>
    <point x="115.89" y="63.06" pressure="0.91"/>
  </stroke>
  <stroke id="382" atlas="0" sx="1047" sy="76" w="18" h="17" x="132" y="52" layer="0" colour="#CBB9A1" size="10.52">
    <point x="139.5" y="59.5" pressure="0.91"/>
    <point x="141.78" y="60.81" pressure="0.91"/>
  </stroke>
  <stroke id="383" atlas="0" sx="1468" sy="57" w="15" h="18" x="53" y="104" layer="0" colour="#BAB5B6" size="10.52">
    <point x="60.5" y="111.5" pressure="0.91"/>
    <point x="60.36" y="114.13" pressure="0.91"/>
  </stroke>
  <stroke id="384" atlas="0" sx="1564" sy="19" w="16" h="18" x="0" y="61" layer="0" colour="#160C2A" size="10.52">
    <point x="8.5" y="71.5" pressure="0.91"/>
    <point x="8.05" y="68.91" pressure="0.91"/>
  </stroke>
  <stroke id="385" atlas="0" sx="648" sy="0" w="17" h="18" x="103" y="141" layer="0" colour="#3B3935" size="10.52">
    <point x="112.5" y="151.5" pressure="0.91"/>
    <point x="111.22" y="149.2" pressure="0.91"/>
  </stroke>
  <stroke id="386" atlas="0" sx="666" sy="0" w="17" h="18" x="30" y="187" layer="0" colour="#B86F35" size="10.52">
    <point x="37.5" y="194.5" pressure="0.91"/>
    <point x="38.79" y="196.79" pressure="0.91"/>
  </stroke>
  <stroke id="387" atlas="0" sx="1225" sy="95" w="17" h="17" x="178" y="8" layer="0" colour="#E6DDD9" size="10.52">
    <point x="187.5" y="17.5" pressure="0.91"/>
    <point x="185.95" y="15.38" pressure="0.91"/>
  </stroke>
  <stroke id="388" atlas="0" sx="1243" sy="95" w="17" h="17" x="274" y="221" layer="0" colour="#FFF7F5" size="10.52">
    <point x="283.5" y="230.5" pressure="0.91"/>
    <point x="281.62" y="228.66" pressure="0.91"/>
  </stroke>
  <stroke id="389" atlas="0" sx="1356" sy="131" w="18" h="16" x="90" y="9" layer="0" colour="#ADA4A2" size="10.52">
    <point x="100.5" y="17.5" pressure="0.91"/>
    <point x="97.89" y="17.21" pressure="0.91"/>
  </stroke>
  <stroke id="390" atlas="0" sx="962" sy="166" w="18" h="15" x="267" y="191" layer="0" colour="#262626" size="10.52">
    <point x="274.5" y="198.5" pressure="0.91"/>
    <point x="277.13" y="198.5" pressure="0.91"/>
  </stroke>
  <stroke id="391" atlas="0" sx="241" sy="183" w="16" h="13" x="244" y="0" layer="0" colour="#9A7C64" size="10.52">
    <point x="251.5" y="5.5" pressure="0.91"/>
    <point x="252.28" y="2.99" pressure="0.91"/>
  </stroke>
  <stroke id="392" atlas="0" sx="1261" sy="95" w="17" h="17" x="5" y="152" layer="0" colour="#741229" size="10.52">
    <point x="12.5" y="159.5" pressure="0.91"/>
    <point x="14.5" y="161.21" pressure="0.91"/>
  </stroke>
  <stroke id="393" atlas="0" sx="1484" sy="57" w="15" h="18" x="240" y="78" layer="0" colour="#BFBBC0" size="10.52">
    <point x="247.5" y="88.5" pressure="0.91"/>
    <point x="247.47" y="85.87" pressure="0.91"/>
  </stroke>
  <stroke id="394" atlas="0" sx="1279" sy="95" w="17" h="17" x="116" y="79" layer="0" colour="#BB9186" size="10.52">
    <point x="125.5" y="88.5" pressure="0.91"/>
    <point x="123.75" y="86.54" pressure="0.91"/>
  </stroke>
  <stroke id="395" atlas="0" sx="361" sy="166" w="14" h="16" x="0" y="80" layer="0" colour="#1D0F2A" size="10.52">
    <point x="6.5" y="88.5" pressure="0.91"/>
    <point x="4.08" y="87.47" pressure="0.91"/>
  </stroke>
  <stroke id="396" atlas="0" sx="981" sy="166" w="18" h="15" x="109" y="207" layer="0" colour="#BF6941" size="10.52">
    <point x="116.5" y="214.5" pressure="0.91"/>
    <point x="119.13" y="214.65" pressure="0.91"/>
  </stroke>
  <stroke id="397" atlas="0" sx="1297" sy="95" w="17" h="17" x="175" y="141" layer="0" colour="#918183" size="10.52">
    <point x="184.5" y="150.5" pressure="0.91"/>
    <point x="182.9" y="148.41" pressure="0.91"/>
  </stroke>
  <stroke id="398" atlas="0" sx="1581" sy="19" w="16" h="18" x="302" y="44" layer="0" colour="#818283" size="10.52">
    <point x="310.5" y="54.5" pressure="0.91"/>
    <point x="310.09" y="51.9" pressure="0.91"/>
  </stroke>
  <stroke id="399" atlas="0" sx="517" sy="76" w="11" h="18" x="0" y="156" layer="0" colour="#74120C" size="10.52">
    <point x="2.5" y="163.5" pressure="0.91"/>
    <point x="2.69" y="166.12" pressure="0.91"/>
  </stroke>
  <stroke id="400" atlas="0" sx="1315" sy="95" w="17" h="17" x="118" y="89" layer="0" colour="#DAC6A4" size="10.52">
    <point x="125.5" y="96.5" pressure="0.91"/>
    <point x="127.66" y="98.0" pressure="0.91"/>
  </stroke>
  <stroke id="401" atlas="0" sx="684" sy="0" w="17" h="18" x="282" y="90" layer="0" colour="#EAE5D8" size="10.52">
    <point x="291.5" y="100.5" pressure="0.91"/>
    <point x="290.03" y="98.32" pressure="0.91"/>
  </stroke>
  <stroke id="402" atlas="0" sx="702" sy="0" w="17" h="18" x="250" y="48" layer="0" colour="#352104" size="10.52">
    <point x="257.5" y="55.5" pressure="0.91"/>
    <point x="258.85" y="57.76" pressure="0.91"/>
  </stroke>
  <stroke id="403" atlas="0" sx="1066" sy="76" w="18" h="17" x="41" y="8" layer="0" colour="#CDC9C4" size="10.52">
    <point x="51.5" y="17.5" pressure="0.91"/>
    <point x="49.26" y="16.13" pressure="0.91"/>
  </stroke>
  <stroke id="404" atlas="0" sx="1085" sy="76" w="18" h="17" x="206" y="204" layer="0" colour="#B6400D" size="10.52">
    <point x="213.5" y="213.5" pressure="0.91"/>
    <point x="215.76" y="212.15" pressure="0.91"/>
  </stroke>
  <stroke id="405" atlas="0" sx="1831" sy="166" w="15" h="15" x="160" y="225" layer="0" colour="#F6EBDA" size="10.52">
    <point x="167.5" y="235.5" pressure="0.91"/>
    <point x="167.43" y="232.87" pressure="0.91"/>
  </stroke>
  <stroke id="406" atlas="0" sx="529" sy="76" w="11" h="18" x="309" y="41" layer="0" colour="#BBBBBE" size="10.52">
    <point x="316.5" y="51.5" pressure="0.91"/>
    <point x="317.42" y="49.04" pressure="0.91"/>
  </stroke>
  <stroke id="407" atlas="0" sx="1598" sy="19" w="16" h="18" x="255" y="136" layer="0" colour="#54534D" size="10.52">
    <point x="263.5" y="143.5" pressure="0.91"/>
    <point x="262.43" y="145.9" pressure="0.91"/>
  </stroke>
  <stroke id="408" atlas="0" sx="1333" sy="95" w="17" h="17" x="34" y="84" layer="0" colour="#866C63" size="10.52">
    <point x="41.5" y="91.5" pressure="0.91"/>
    <point x="43.04" y="93.64" pressure="0.91"/>
  </stroke>
  <stroke id="409" atlas="0" sx="1351" sy="95" w="17" h="17" x="72" y="5" layer="0" colour="#948B88" size="10.52">
    <point x="81.5" y="12.5" pressure="0.91"/>
    <point x="79.69" y="14.41" pressure="0.91"/>
  </stroke>
  <stroke id="410" atlas="0" sx="415" sy="166" w="11" h="16" x="309" y="66" layer="0" colour="#908E8E" size="10.52">
    <point x="319.5" y="74.5" pressure="0.91"/>
    <point x="317.05" y="73.54" pressure="0.91"/>
  </stroke>
  <stroke id="411" atlas="0" sx="1375" sy="131" w="18" h="16" x="246" y="106" layer="0" colour="#9D9894" size="10.52">
    <point x="256.5" y="113.5" pressure="0.91"/>
    <point x="253.89" y="113.82" pressure="0.91"/>
  </stroke>
  <stroke id="412" atlas="0" sx="1615" sy="19" w="16" h="18" x="170" y="182" layer="0" colour="#DA6030" size="10.52">
    <point x="177.5" y="192.5" pressure="0.91"/>
    <point x="177.91" y="189.9" pressure="0.91"/>
  </stroke>
  <stroke id="413" atlas="0" sx="1394" sy="131" w="18" h="16" x="131" y="107" layer="0" colour="#ACA277" size="10.52">
    <point x="138.5" y="115.5" pressure="0.91"/>
    <point x="141.08" y="115.0" pressure="0.91"/>
  </stroke>
  <stroke id="414" atlas="0" sx="1369" sy="95" w="17" h="17" x="158" y="113" layer="0" colour="#010101" size="10.52">
    <point x="165.5" y="120.5" pressure="0.91"/>
    <point x="167.44" y="122.27" pressure="0.91"/>
  </stroke>
  <stroke id="415" atlas="0" sx="720" sy="0" w="17" h="18" x="33" y="55" layer="0" colour="#CFBEBC" size="10.52">
    <point x="42.5" y="62.5" pressure="0.91"/>
    <point x="41.2" y="64.79" pressure="0.91"/>
  </stroke>
  <stroke id="416" atlas="0" sx="1000" sy="166" w="18" h="15" x="186" y="58" layer="0" colour="#D5C3BE" size="10.52">
    <point x="196.5" y="65.5" pressure="0.91"/>
    <point x="193.87" y="65.56" pressure="0.91"/>
  </stroke>
  <stroke id="417" atlas="0" sx="1500" sy="57" w="15" h="18" x="269" y="15" layer="0" colour="#938989" size="10.52">
    <point x="276.5" y="22.5" pressure="0.91"/>
    <point x="276.51" y="25.13" pressure="0.91"/>
  </stroke>
  <stroke id="418" atlas="0" sx="1632" sy="19" w="16" h="18" x="170" y="84" layer="0" colour="#D5CECB" size="10.52">
    <point x="178.5" y="94.5" pressure="0.91"/>
    <point x="178.06" y="91.91" pressure="0.91"/>
  </stroke>
  <stroke id="419" atlas="0" sx="1387" sy="95" w="17" h="17" x="282" y="0" layer="0" colour="#BDB4AD" size="10.52">
    <point x="291.5" y="9.5" pressure="0.91"/>
    <point x="289.58" y="7.7" pressure="0.91"/>
  </stroke>
  <stroke id="420" atlas="0" sx="1649" sy="19" w="16" h="18" x="261" y="47" layer="0" colour="#7F6C2E" size="10.52">
    <point x="268.5" y="54.5" pressure="0.91"/>
    <point x="268.85" y="57.11" pressure="0.91"/>
  </stroke>
  <stroke id="421" atlas="0" sx="1104" sy="76" w="18" h="17" x="254" y="127" layer="0" colour="#969390" size="10.52">
    <point x="261.5" y="134.5" pressure="0.91"/>
    <point x="263.79" y="135.8" pressure="0.91"/>
  </stroke>
  <stroke id="422" atlas="0" sx="1405" sy="95" w="17" h="17" x="39" y="19" layer="0" colour="#DBCFC5" size="10.52">
    <point x="46.5" y="28.5" pressure="0.91"/>
    <point x="48.05" y="26.38" pressure="0.91"/>
  </stroke>
  <stroke id="423" atlas="0" sx="1423" sy="95" w="17" h="17" x="239" y="52" layer="0" colour="#CAC9CF" size="10.52">
    <point x="246.5" y="61.5" pressure="0.91"/>
    <point x="248.13" y="59.44" pressure="0.91"/>
  </stroke>
  <stroke id="424" atlas="0" sx="1666" sy="19" w="16" h="18" x="71" y="213" layer="0" colour="#C37530" size="10.52">
    <point x="79.5" y="220.5" pressure="0.91"/>
    <point x="79.14" y="223.1" pressure="0.91"/>
  </stroke>
  <stroke id="425" atlas="0" sx="738" sy="0" w="17" h="18" x="236" y="151" layer="0" colour="#8E8A8C" size="10.52">
    <point x="245.5" y="161.5" pressure="0.91"/>
    <point x="244.17" y="159.23" pressure="0.91"/>
  </stroke>
  <stroke id="426" atlas="0" sx="1683" sy="19" w="16" h="18" x="210" y="59" layer="0" colour="#A8A296" size="10.52">
    <point x="217.5" y="66.5" pressure="0.91"/>
    <point x="218.16" y="69.05" pressure="0.91"/>
  </stroke>
  <stroke id="427" atlas="0" sx="1700" sy="19" w="16" h="18" x="5" y="220" layer="0" colour="#B49A9E" size="10.52">
    <point x="12.5" y="230.5" pressure="0.91"/>
    <point x="12.82" y="227.89" pressure="0.91"/>
  </stroke>
  <stroke id="428" atlas="0" sx="1413" sy="131" w="18" h="16" x="171" y="206" layer="0" colour="#775461" size="10.52">
    <point x="178.5" y="214.5" pressure="0.91"/>
    <point x="181.04" y="213.83" pressure="0.91"/>
  </stroke>
  <stroke id="429" atlas="0" sx="1432" sy="131" w="18" h="16" x="238" y="220" layer="0" colour="#B2B2AF" size="10.52">
    <point x="245.5" y="228.5" pressure="0.91"/>
    <point x="248.05" y="227.85" pressure="0.91"/>
  </stroke>
  <stroke id="430" atlas="0" sx="1717" sy="19" w="16" h="18" x="183" y="34" layer="0" colour="#E1D7D2" size="10.52">
    <point x="190.5" y="41.5" pressure="0.91"/>
    <point x="191.11" y="44.06" pressure="0.91"/>
  </stroke>
  <stroke id="431" atlas="0" sx="1734" sy="19" w="16" h="18" x="227" y="46" layer="0" colour="#CCC3BE" size="10.52">
    <point x="234.5" y="53.5" pressure="0.91"/>
    <point x="235.13" y="56.05" pressure="0.91"/>
  </stroke>
  <stroke id="432" atlas="0" sx="73" sy="131" w="9" h="17" x="0" y="97" layer="0" colour="#C7C1CB" size="10.52">
    <point x="1.5" y="106.5" pressure="0.91"/>
    <point x="0.0" y="104.74" pressure="0.91"/>
  </stroke>
  <stroke id="433" atlas="0" sx="1751" sy="19" w="16" h="18" x="138" y="213" layer="0" colour="#92591D" size="10.52">
    <point x="146.5" y="220.5" pressure="0.91"/>
    <point x="146.14" y="223.11" pressure="0.91"/>
  </stroke>
  <stroke id="434" atlas="0" sx="0" sy="183" w="17" h="14" x="216" y="226" layer="0" colour="#0D0708" size="10.52">
    <point x="223.5" y="233.5" pressure="0.91"/>
    <point x="225.11" y="235.58" pressure="0.91"/>
  </stroke>
  <stroke id="435" atlas="0" sx="1441" sy="95" w="17" h="17" x="196" y="153" layer="0" colour="#E96564" size="10.52">
    <point x="203.5" y="160.5" pressure="0.91"/>
    <point x="205.13" y="162.57" pressure="0.91"/>
  </stroke>
  <stroke id="436" atlas="0" sx="1768" sy="19" w="16" h="18" x="107" y="104" layer="0" colour="#372E21" size="10.52">
    <point x="114.5" y="111.5" pressure="0.91"/>
    <point x="115.36" y="113.99" pressure="0.91"/>
  </stroke>
  <stroke id="437" atlas="0" sx="756" sy="0" w="17" h="18" x="89" y="192" layer="0" colour="#FF5B57" size="10.52">
    <point x="98.5" y="202.5" pressure="0.91"/>
    <point x="97.13" y="200.25" pressure="0.91"/>
  </stroke>
  <stroke id="438" atlas="0" sx="1459" sy="95" w="17" h="17" x="172" y="118" layer="0" colour="#A19898" size="10.52">
    <point x="179.5" y="125.5" pressure="0.91"/>
    <point x="181.12" y="127.57" pressure="0.91"/>
  </stroke>
  <stroke id="439" atlas="0" sx="1785" sy="19" w="16" h="18" x="50" y="117" layer="0" colour="#BD918D" size="10.52">
    <point x="57.5" y="124.5" pressure="0.91"/>
    <point x="58.33" y="127.0" pressure="0.91"/>
  </stroke>
  <stroke id="440" atlas="0" sx="326" sy="183" w="18" h="12" x="237" y="228" layer="0" colour="#201F10" size="10.52">
    <point x="244.5" y="236.5" pressure="0.91"/>
    <point x="247.11" y="236.18" pressure="0.91"/>
  </stroke>
  <stroke id="441" atlas="0" sx="1802" sy="19" w="16" h="18" x="226" y="81" layer="0" colour="#C7BFBC" size="10.52">
    <point x="234.5" y="88.5" pressure="0.91"/>
    <point x="234.19" y="91.11" pressure="0.91"/>
  </stroke>
  <stroke id="442" atlas="0" sx="1477" sy="95" w="17" h="17" x="244" y="156" layer="0" colour="#625E57" size="10.52">
    <point x="253.5" y="163.5" pressure="0.91"/>
    <point x="251.68" y="165.39" pressure="0.91"/>
  </stroke>
  <stroke id="443" atlas="0" sx="1451" sy="131" w="18" h="16" x="165" y="165" layer="0" colour="#462619" size="10.52">
    <point x="172.5" y="173.5" pressure="0.91"/>
    <point x="175.01" y="172.71" pressure="0.91"/>
  </stroke>
  <stroke id="444" atlas="0" sx="1495" sy="95" w="17" h="17" x="94" y="63" layer="0" colour="#AD9892" size="10.52">
    <point x="103.5" y="72.5" pressure="0.91"/>
    <point x="101.44" y="70.86" pressure="0.91"/>
  </stroke>
  <stroke id="445" atlas="0" sx="1516" sy="57" w="15" h="18" x="180" y="182" layer="0" colour="#BC2D2C" size="10.52">
    <point x="187.5" y="189.5" pressure="0.91"/>
    <point x="187.62" y="192.13" pressure="0.91"/>
  </stroke>
  <stroke id="446" atlas="0" sx="1819" sy="19" w="16" h="18" x="145" y="66" layer="0" colour="#BA9B8A" size="10.52">
    <point x="153.5" y="73.5" pressure="0.91"/>
    <point x="152.68" y="76.0" pressure="0.91"/>
  </stroke>
  <stroke id="447" atlas="0" sx="1836" sy="19" w="16" h="18" x="135" y="121" layer="0" colour="#000000" size="10.52">
    <point x="143.5" y="131.5" pressure="0.91"/>
    <point x="142.47" y="129.08" pressure="0.91"/>
  </stroke>
  <stroke id="448" atlas="0" sx="1513" sy="95" w="17" h="17" x="271" y="151" layer="0" colour="#67645D" size="10.52">
    <point x="278.5" y="160.5" pressure="0.91"/>
    <point x="280.24" y="158.52" pressure="0.91"/>
  </stroke>
  <stroke id="449" atlas="0" sx="1470" sy="131" w="18" h="16" x="205" y="0" layer="0" colour="#E9DBDD" size="10.52">
    <point x="212.5" y="6.5" pressure="0.91"/>
    <point x="214.78" y="7.82" pressure="0.91"/>
  </stroke>
  <stroke id="450" atlas="0" sx="1853" sy="19" w="16" h="18" x="189" y="151" layer="0" colour="#B46740" size="10.52">
    <point x="196.5" y="158.5" pressure="0.91"/>
    <point x="197.23" y="161.03" pressure="0.91"/>
  </stroke>
  <stroke id="451" atlas="0" sx="1489" sy="131" w="18" h="16" x="195" y="53" layer="0" colour="#E7D9D4" size="10.52">
    <point x="202.5" y="60.5" pressure="0.91"/>
    <point x="205.01" y="61.28" pressure="0.91"/>
  </stroke>
  <stroke id="452" atlas="0" sx="1870" sy="19" w="16" h="18" x="28" y="40" layer="0" colour="#4B2F5F" size="10.52">
    <point x="35.5" y="47.5" pressure="0.91"/>
    <point x="36.24" y="50.02" pressure="0.91"/>
  </stroke>
  <stroke id="453" atlas="0" sx="1508" sy="131" w="18" h="16" x="94" y="182" layer="0" colour="#CC8235" size="10.52">
    <point x="101.5" y="189.5" pressure="0.91"/>
    <point x="104.1" y="189.92" pressure="0.91"/>
  </stroke>
  <stroke id="454" atlas="0" sx="1527" sy="131" w="18" h="16" x="151" y="56" layer="0" colour="#886D5B" size="10.52">
    <point x="158.5" y="63.5" pressure="0.91"/>
    <point x="161.11" y="63.81" pressure="0.91"/>
  </stroke>
  <stroke id="455" atlas="0" sx="1019" sy="166" w="18" h="15" x="109" y="140" layer="0" colour="#000000" size="10.52">
    <point x="119.5" y="147.5" pressure="0.91"/>
    <point x="116.87" y="147.58" pressure="0.91"/>
  </stroke>
  <stroke id="456" atlas="0" sx="1531" sy="95" w="17" h="17" x="68" y="117" layer="0" colour="#6E605B" size="10.52">
    <point x="75.5" y="126.5" pressure="0.91"/>
    <point x="77.44" y="124.72" pressure="0.91"/>
  </stroke>
  <stroke id="457" atlas="0" sx="1887" sy="19" w="16" h="18" x="214" y="180" layer="0" colour="#EBC483" size="10.52">
    <point x="221.5" y="187.5" pressure="0.91"/>
    <point x="222.43" y="189.96" pressure="0.91"/>
  </stroke>
  <stroke id="458" atlas="0" sx="1904" sy="19" w="16" h="18" x="5" y="20" layer="0" colour="#030208" size="10.52">
    <point x="13.5" y="30.5" pressure="0.91"/>
    <point x="12.74" y="27.98" pressure="0.91"/>
  </stroke>
  <stroke id="459" atlas="0" sx="1921" sy="19" w="16" h="18" x="16" y="189" layer="0" colour="#CD6055" size="10.52">
    <point x="24.5" y="196.5" pressure="0.91"/>
    <point x="24.04" y="199.09" pressure="0.91"/>
  </stroke>
  <stroke id="460" atlas="0" sx="258" sy="183" w="16" h="13" x="258" y="0" layer="0" colour="#7F7342" size="10.52">
    <point x="265.5" y="2.5" pressure="0.91"/>
    <point x="266.59" y="4.89" pressure="0.91"/>
  </stroke>
  <stroke id="461" atlas="0" sx="1549" sy="95" w="17" h="17" x="42" y="45" layer="0" colour="#D3C2BD" size="10.52">
    <point x="49.5" y="54.5" pressure="0.91"/>
    <point x="51.11" y="52.42" pressure="0.91"/>
  </stroke>
  <stroke id="462" atlas="0" sx="1546" sy="131" w="18" h="16" x="42" y="151" layer="0" colour="#FFA364" size="10.52">
    <point x="49.5" y="158.5" pressure="0.91"/>
    <point x="52.02" y="159.24" pressure="0.91"/>
  </stroke>
  <stroke id="463" atlas="0" sx="1565" sy="131" w="18" h="16" x="139" y="117" layer="0" colour="#000000" size="10.52">
    <point x="146.5" y="125.5" pressure="0.91"/>
    <point x="149.01" y="124.73" pressure="0.91"/>
  </stroke>
  <stroke id="464" atlas="0" sx="1979" sy="113" w="15" h="17" x="305" y="128" layer="0" colour="#B8B3A6" size="10.52">
    <point x="312.5" y="137.5" pressure="0.91"/>
    <point x="314.3" y="135.58" pressure="0.91"/>
  </stroke>
  <stroke id="465" atlas="0" sx="1584" sy="131" w="18" h="16" x="277" y="7" layer="0" colour="#918685" size="10.52">
    <point x="287.5" y="15.5" pressure="0.91"/>
    <point x="285.12" y="14.37" pressure="0.91"/>
  </stroke>
  <stroke id="466" atlas="0" sx="1567" sy="95" w="17" h="17" x="45" y="141" layer="0" colour="#E1675A" size="10.52">
    <point x="54.5" y="148.5" pressure="0.91"/>
    <point x="52.76" y="150.47" pressure="0.91"/>
  </stroke>
  <stroke id="467" atlas="0" sx="1603" sy="131" w="18" h="16" x="69" y="41" layer="0" colour="#C2B3AE" size="10.52">
    <point x="79.5" y="49.5" pressure="0.91"/>
    <point x="77.08" y="48.47" pressure="0.91"/>
  </stroke>
  <stroke id="468" atlas="0" sx="1038" sy="166" w="18" h="15" x="205" y="100" layer="0" colour="#E7DAD6" size="10.52">
    <point x="212.5" y="107.5" pressure="0.91"/>
    <point x="215.13" y="107.64" pressure="0.91"/>
  </stroke>
  <stroke id="469" atlas="0" sx="1532" sy="57" w="15" h="18" x="263" y="42" layer="0" colour="#A89570" size="10.52">
    <point x="270.5" y="49.5" pressure="0.91"/>
    <point x="270.56" y="52.13" pressure="0.91"/>
  </stroke>
  <stroke id="470" atlas="0" sx="0" sy="131" w="13" h="17" x="307" y="115" layer="0" colour="#B3ACA2" size="10.52">
    <point x="314.5" y="124.5" pressure="0.91"/>
    <point x="316.64" y="122.97" pressure="0.91"/>
  </stroke>
  <stroke id="471" atlas="0" sx="1938" sy="19" w="16" h="18" x="33" y="124" layer="0" colour="#600B2C" size="10.52">
    <point x="41.5" y="131.5" pressure="0.91"/>
    <point x="40.88" y="134.06" pressure="0.91"/>
  </stroke>
  <stroke id="472" atlas="0" sx="1057" sy="166" w="18" h="15" x="263" y="186" layer="0" colour="#020202" size="10.52">
    <point x="270.5" y="193.5" pressure="0.91"/>
    <point x="273.13" y="193.5" pressure="0.91"/>
  </stroke>
  <stroke id="473" atlas="0" sx="1585" sy="95" w="17" h="17" x="63" y="13" layer="0" colour="#B1ABA1" size="10.52">
    <point x="72.5" y="20.5" pressure="0.91"/>
    <point x="70.62" y="22.34" pressure="0.91"/>
  </stroke>
  <stroke id="474" atlas="0" sx="1076" sy="166" w="18" h="15" x="98" y="225" layer="0" colour="#A697AD" size="10.52">
    <point x="105.5" y="232.5" pressure="0.91"/>
    <point x="107.79" y="233.79" pressure="0.91"/>
  </stroke>
  <stroke id="475" atlas="0" sx="1622" sy="131" w="18" h="16" x="15" y="15" layer="0" colour="#0E0D32" size="10.52">
    <point x="22.5" y="22.5" pressure="0.91"/>
    <point x="25.09" y="22.98" pressure="0.91"/>
  </stroke>
  <stroke id="476" atlas="0" sx="1603" sy="95" w="17" h="17" x="243" y="220" layer="0" colour="#625F57" size="10.52">
    <point x="250.5" y="229.5" pressure="0.91"/>
    <point x="252.47" y="227.76" pressure="0.91"/>
  </stroke>
  <stroke id="477" atlas="0" sx="1641" sy="131" w="18" h="16" x="180" y="63" layer="0" colour="#AFA29D" size="10.52">
    <point x="190.5" y="70.5" pressure="0.91"/>
    <point x="187.96" y="71.18" pressure="0.91"/>
  </stroke>
  <stroke id="478" atlas="0" sx="1660" sy="131" w="18" h="16" x="247" y="172" layer="0" colour="#3C2D18" size="10.52">
    <point x="254.5" y="180.5" pressure="0.91"/>
    <point x="256.98" y="179.63" pressure="0.91"/>
  </stroke>
  <stroke id="479" atlas="0" sx="1548" sy="57" w="15" h="18" x="30" y="12" layer="0" colour="#A29B92" size="10.52">
    <point x="37.5" y="19.5" pressure="0.91"/>
    <point x="37.57" y="22.13" pressure="0.91"/>
  </stroke>
  <stroke id="480" atlas="0" sx="18" sy="183" w="16" h="14" x="84" y="0" layer="0" colour="#B2A8A8" size="10.52">
    <point x="92.5" y="3.5" pressure="0.91"/>
    <point x="91.9" y="6.06" pressure="0.91"/>
  </stroke>
  <stroke id="481" atlas="0" sx="1955" sy="19" w="16" h="18" x="265" y="53" layer="0" colour="#9A8F87" size="10.52">
    <point x="272.5" y="60.5" pressure="0.91"/>
    <point x="272.72" y="63.12" pressure="0.91"/>
  </stroke>
  <stroke id="482" atlas="0" sx="774" sy="0" w="17" h="18" x="4" y="190" layer="0" colour="#923E25" size="10.52">
    <point x="13.5" y="200.5" pressure="0.91"/>
    <point x="12.12" y="198.26" pressure="0.91"/>
  </stroke>
  <stroke id="483" atlas="0" sx="1972" sy="19" w="16" h="18" x="79" y="118" layer="0" colour="#96918A" size="10.52">
    <point x="87.5" y="125.5" pressure="0.91"/>
    <point x="87.23" y="128.12" pressure="0.91"/>
  </stroke>
  <stroke id="484" atlas="0" sx="1679" sy="131" w="18" h="16" x="57" y="10" layer="0" colour="#9D9892" size="10.52">
    <point x="64.5" y="18.5" pressure="0.91"/>
    <point x="67.11" y="18.16" pressure="0.91"/>
  </stroke>
  <stroke id="485" atlas="0" sx="1621" sy="95" w="17" h="17" x="68" y="109" layer="0" colour="#8A8081" size="10.52">
    <point x="75.5" y="118.5" pressure="0.91"/>
    <point x="77.04" y="116.37" pressure="0.91"/>
  </stroke>
  <stroke id="486" atlas="0" sx="1564" sy="57" w="15" h="18" x="177" y="94" layer="0" colour="#BCB6B3" size="10.52">
    <point x="184.5" y="101.5" pressure="0.91"/>
    <point x="184.43" y="104.13" pressure="0.91"/>
  </stroke>
  <stroke id="487" atlas="0" sx="1698" sy="131" w="18" h="16" x="227" y="124" layer="0" colour="#D9D0D7" size="10.52">
    <point x="234.5" y="131.5" pressure="0.91"/>
    <point x="237.05" y="132.13" pressure="0.91"/>
  </stroke>
  <stroke id="488" atlas="0" sx="1639" sy="95" w="17" h="17" x="62" y="83" layer="0" colour="#BFB8B1" size="10.52">
    <point x="71.5" y="90.5" pressure="0.91"/>
    <point x="69.52" y="92.23" pressure="0.91"/>
  </stroke>
  <stroke id="489" atlas="0" sx="1580" sy="57" w="15" h="18" x="200" y="194" layer="0" colour="#F15F3E" size="10.52">
    <point x="207.5" y="204.5" pressure="0.91"/>
    <point x="207.51" y="201.87" pressure="0.91"/>
  </stroke>
  <stroke id="490" atlas="0" sx="1657" sy="95" w="17" h="17" x="38" y="174" layer="0" colour="#F78D49" size="10.52">
    <point x="45.5" y="181.5" pressure="0.91"/>
    <point x="47.29" y="183.42" pressure="0.91"/>
  </stroke>
  <stroke id="491" atlas="0" sx="1675" sy="95" w="17" h="17" x="33" y="139" layer="0" colour="#AE8E72" size="10.52">
    <point x="42.5" y="148.5" pressure="0.91"/>
    <point x="40.35" y="146.99" pressure="0.91"/>
  </stroke>
  <stroke id="492" atlas="0" sx="1717" sy="131" w="18" h="16" x="192" y="104" layer="0" colour="#CAC2BF" size="10.52">
    <point x="202.5" y="112.5" pressure="0.91"/>
    <point x="199.88" y="112.28" pressure="0.91"/>
  </stroke>
  <stroke id="493" atlas="0" sx="1989" sy="19" w="16" h="18" x="56" y="174" layer="0" colour="#FAA75E" size="10.52">
    <point x="63.5" y="184.5" pressure="0.91"/>
    <point x="63.7" y="181.88" pressure="0.91"/>
  </stroke>
  <stroke id="494" atlas="0" sx="466" sy="76" w="12" h="18" x="0" y="190" layer="0" colour="#BEABB6" size="10.52">
    <point x="4.5" y="200.5" pressure="0.91"/>
    <point x="3.37" y="198.12" pressure="0.91"/>
  </stroke>
  <stroke id="495" atlas="0" sx="116" sy="183" w="17" h="13" x="53" y="0" layer="0" colour="#C2BFC0" size="10.52">
    <point x="62.5" y="3.5" pressure="0.91"/>
    <point x="60.78" y="5.49" pressure="0.91"/>
  </stroke>
  <stroke id="496" atlas="0" sx="2006" sy="19" w="16" h="18" x="35" y="45" layer="0" colour="#B5A8A4" size="10.52">
    <point x="42.5" y="52.5" pressure="0.91"/>
    <point x="42.78" y="55.12" pressure="0.91"/>
  </stroke>
  <stroke id="497" atlas="0" sx="1693" sy="95" w="17" h="17" x="27" y="54" layer="0" colour="#7D7175" size="10.52">
    <point x="36.5" y="61.5" pressure="0.91"/>
    <point x="34.6" y="63.32" pressure="0.91"/>
  </stroke>
  <stroke id="498" atlas="0" sx="2023" sy="19" w="16" h="18" x="155" y="84" layer="0" colour="#C5A789" size="10.52">
    <point x="163.5" y="91.5" pressure="0.91"/>
    <point x="162.4" y="93.89" pressure="0.91"/>
  </stroke>
  <stroke id="499" atlas="0" sx="1711" sy="95" w="17" h="17" x="258" y="102" layer="0" colour="#4C463E" size="10.52">
    <point x="267.5" y="111.5" pressure="0.91"/>
    <point x="265.47" y="109.83" pressure="0.91"/>
  </stroke>
  <stroke id="500" atlas="0" sx="1736" sy="131" w="18" h="16" x="153" y="183" layer="0" colour="#C82837" size="10.52">
    <point x="163.5" y="190.5" pressure="0.91"/>
    <point x="161.0" y="191.31" pressure="0.91"/>
  </stroke>
  <stroke id="501" atlas="0" sx="1729" sy="95" w="17" h="17" x="25" y="170" layer="0" colour="#CE8548" size="10.52">
    <point x="32.5" y="177.5" pressure="0.91"/>
    <point x="34.39" y="179.33" pressure="0.91"/>
  </stroke>
  <stroke id="502" atlas="0" sx="0" sy="38" w="16" h="18" x="180" y="165" layer="0" colour="#903615" size="10.52">
    <point x="188.5" y="172.5" pressure="0.91"/>
    <point x="187.51" y="174.94" pressure="0.91"/>
  </stroke>
  <stroke id="503" atlas="0" sx="792" sy="0" w="17" h="18" x="49" y="202" layer="0" colour="#F16047" size="10.52">
    <point x="58.5" y="212.5" pressure="0.91"/>
    <point x="57.08" y="210.29" pressure="0.91"/>
  </stroke>
  <stroke id="504" atlas="0" sx="17" sy="38" w="16" h="18" x="102" y="29" layer="0" colour="#6B5F32" size="10.52">
    <point x="109.5" y="36.5" pressure="0.91"/>
    <point x="109.95" y="39.09" pressure="0.91"/>
  </stroke>
  <stroke id="505" atlas="0" sx="34" sy="38" w="16" h="18" x="98" y="5" layer="0" colour="#C1BCB5" size="10.52">
    <point x="105.5" y="12.5" pressure="0.91"/>
    <point x="106.23" y="15.03" pressure="0.91"/>
  </stroke>
  <stroke id="506" atlas="0" sx="51" sy="38" w="16" h="18" x="41" y="161" layer="0" colour="#E56953" size="10.52">
    <point x="49.5" y="171.5" pressure="0.91"/>
    <point x="48.49" y="169.07" pressure="0.91"/>
  </stroke>
  <stroke id="507" atlas="0" sx="1755" sy="131" w="18" h="16" x="42" y="186" layer="0" colour="#BD643C" size="10.52">
    <point x="49.5" y="194.5" pressure="0.91"/>
    <point x="52.11" y="194.2" pressure="0.91"/>
  </stroke>
  <stroke id="508" atlas="0" sx="68" sy="38" w="16" h="18" x="23" y="120" layer="0" colour="#775D53" size="10.52">
    <point x="31.5" y="130.5" pressure="0.91"/>
    <point x="30.39" y="128.12" pressure="0.91"/>
  </stroke>
  <stroke id="509" atlas="0" sx="1596" sy="57" w="15" h="18" x="244" y="123" layer="0" colour="#A4A2A2" size="10.52">
    <point x="251.5" y="133.5" pressure="0.91"/>
    <point x="251.4" y="130.87" pressure="0.91"/>
  </stroke>
  <stroke id="510" atlas="0" sx="427" sy="166" w="11" h="16" x="0" y="73" layer="0" colour="#4F338F" size="10.52">
    <point x="0.5" y="81.5" pressure="0.91"/>
    <point x="3.1" y="81.1" pressure="0.91"/>
  </stroke>
  <stroke id="511" atlas="0" sx="1747" sy="95" w="17" h="17" x="91" y="75" layer="0" colour="#B1ABAC" size="10.52">
    <point x="100.5" y="82.5" pressure="0.91"/>
    <point x="98.58" y="84.3" pressure="0.91"/>
  </stroke>
  <stroke id="512" atlas="0" sx="127" sy="198" w="17" h="11" x="189" y="229" layer="0" colour="#351D1F" size="10.52">
    <point x="196.5" y="238.5" pressure="0.91"/>
    <point x="198.46" y="236.75" pressure="0.91"/>
  </stroke>
  <stroke id="513" atlas="0" sx="1774" sy="131" w="18" h="16" x="75" y="32" layer="0" colour="#DDD4C5" size="10.52">
    <point x="82.5" y="40.5" pressure="0.91"/>
    <point x="85.07" y="39.96" pressure="0.91"/>
  </stroke>
  <stroke id="514" atlas="0" sx="1765" sy="95" w="17" h="17" x="139" y="102" layer="0" colour="#6D5442" size="10.52">
    <point x="146.5" y="111.5" pressure="0.91"/>
    <point x="148.54" y="109.84" pressure="0.91"/>
  </stroke>
  <stroke id="515" atlas="0" sx="1123" sy="76" w="18" h="17" x="204" y="221" layer="0" colour="#000000" size="10.52">
    <point x="211.5" y="230.5" pressure="0.91"/>
    <point x="213.8" y="229.23" pressure="0.91"/>
  </stroke>
  <stroke id="516" atlas="0" sx="1142" sy="76" w="18" h="17" x="6" y="139" layer="0" colour="#A18786" size="10.52">
    <point x="13.5" y="146.5" pressure="0.91"/>
    <point x="15.78" y="147.81" pressure="0.91"/>
  </stroke>
  <stroke id="517" atlas="0" sx="1793" sy="131" w="18" h="16" x="65" y="159" layer="0" colour="#D14846" size="10.52">
    <point x="72.5" y="166.5" pressure="0.91"/>
    <point x="75.05" y="167.13" pressure="0.91"/>
  </stroke>
  <stroke id="518" atlas="0" sx="345" sy="183" w="18" h="12" x="99" y="0" layer="0" colour="#CEC2C1" size="10.52">
    <point x="109.5" y="3.5" pressure="0.91"/>
    <point x="107.03" y="4.4" pressure="0.91"/>
  </stroke>
  <stroke id="519" atlas="0" sx="85" sy="38" w="16" h="18" x="210" y="10" layer="0" colour="#C7C1B9" size="10.52">
    <point x="217.5" y="17.5" pressure="0.91"/>
    <point x="217.92" y="20.1" pressure="0.91"/>
  </stroke>
  <stroke id="520" atlas="0" sx="1812" sy="131" w="18" h="16" x="258" y="224" layer="0" colour="#585548" size="10.52">
    <point x="265.5" y="231.5" pressure="0.91"/>
    <point x="267.87" y="232.65" pressure="0.91"/>
  </stroke>
  <stroke id="521" atlas="0" sx="1831" sy="131" w="18" h="16" x="86" y="206" layer="0" colour="#FF8C5B" size="10.52">
    <point x="93.5" y="214.5" pressure="0.91"/>
    <point x="96.09" y="214.05" pressure="0.91"/>
  </stroke>
  <stroke id="522" atlas="0" sx="1161" sy="76" w="18" h="17" x="49" y="14" layer="0" colour="#BEB9B0" size="10.52">
    <point x="56.5" y="23.5" pressure="0.91"/>
    <point x="58.76" y="22.16" pressure="0.91"/>
  </stroke>
  <stroke id="523" atlas="0" sx="102" sy="38" w="16" h="18" x="41" y="116" layer="0" colour="#5C170C" size="10.52">
    <point x="49.5" y="126.5" pressure="0.91"/>
    <point x="49.18" y="123.89" pressure="0.91"/>
  </stroke>
  <stroke id="524" atlas="0" sx="810" sy="0" w="17" h="18" x="272" y="133" layer="0" colour="#A8A8AE" size="10.52">
    <point x="279.5" y="143.5" pressure="0.91"/>
    <point x="280.99" y="141.33" pressure="0.91"/>
  </stroke>
  <stroke id="525" atlas="0" sx="1612" sy="57" w="15" h="18" x="278" y="96" layer="0" colour="#CDC9BB" size="10.52">
    <point x="285.5" y="103.5" pressure="0.91"/>
    <point x="285.49" y="106.13" pressure="0.91"/>
  </stroke>
  <stroke id="526" atlas="0" sx="1783" sy="95" w="17" h="17" x="199" y="15" layer="0" colour="#E3DBD2" size="10.52">
    <point x="208.5" y="24.5" pressure="0.91"/>
    <point x="206.44" y="22.86" pressure="0.91"/>
  </stroke>
  <stroke id="527" atlas="0" sx="828" sy="0" w="17" h="18" x="5" y="97" layer="0" colour="#82706D" size="10.52">
    <point x="14.5" y="107.5" pressure="0.91"/>
    <point x="13.26" y="105.18" pressure="0.91"/>
  </stroke>
  <stroke id="528" atlas="0" sx="1180" sy="76" w="18" h="17" x="161" y="44" layer="0" colour="#201607" size="10.52">
    <point x="168.5" y="51.5" pressure="0.91"/>
    <point x="170.85" y="52.67" pressure="0.91"/>
  </stroke>
  <stroke id="529" atlas="0" sx="119" sy="38" w="16" h="18" x="296" y="64" layer="0" colour="#DAD7D5" size="10.52">
    <point x="304.5" y="74.5" pressure="0.91"/>
    <point x="303.84" y="71.96" pressure="0.91"/>
  </stroke>
  <stroke id="530" atlas="0" sx="1801" sy="95" w="17" h="17" x="111" y="201" layer="0" colour="#DD8442" size="10.52">
    <point x="120.5" y="210.5" pressure="0.91"/>
    <point x="118.68" y="208.6" pressure="0.91"/>
  </stroke>
  <stroke id="531" atlas="0" sx="1850" sy="131" w="18" h="16" x="69" y="166" layer="0" colour="#D49042" size="10.52">
    <point x="76.5" y="173.5" pressure="0.91"/>
    <point x="78.96" y="174.44" pressure="0.91"/>
  </stroke>
  <stroke id="532" atlas="0" sx="136" sy="38" w="16" h="18" x="146" y="222" layer="0" colour="#D8BDA7" size="10.52">
    <point x="153.5" y="229.5" pressure="0.91"/>
    <point x="153.94" y="232.09" pressure="0.91"/>
  </stroke>
  <stroke id="533" atlas="0" sx="846" sy="0" w="17" h="18" x="73" y="131" layer="0" colour="#856D62" size="10.52">
    <point x="82.5" y="141.5" pressure="0.91"/>
    <point x="81.24" y="139.19" pressure="0.91"/>
  </stroke>
  <stroke id="534" atlas="0" sx="153" sy="38" w="16" h="18" x="78" y="184" layer="0" colour="#FF6D43" size="10.52">
    <point x="85.5" y="191.5" pressure="0.91"/>
    <point x="86.11" y="194.06" pressure="0.91"/>
  </stroke>
  <stroke id="535" atlas="0" sx="170" sy="38" w="16" h="18" x="96" y="52" layer="0" colour="#56430D" size="10.52">
    <point x="103.5" y="62.5" pressure="0.91"/>
    <point x="104.43" y="60.04" pressure="0.91"/>
  </stroke>
  <stroke id="536" atlas="0" sx="187" sy="38" w="16" h="18" x="44" y="66" layer="0" colour="#ACA79D" size="10.52">
    <point x="52.5" y="73.5" pressure="0.91"/>
    <point x="52.16" y="76.11" pressure="0.91"/>
  </stroke>
  <stroke id="537" atlas="0" sx="864" sy="0" w="17" h="18" x="29" y="72" layer="0" colour="#A08D8A" size="10.52">
    <point x="36.5" y="79.5" pressure="0.91"/>
    <point x="37.92" y="81.71" pressure="0.91"/>
  </stroke>
  <stroke id="538" atlas="0" sx="134" sy="183" w="17" h="13" x="47" y="0" layer="0" colour="#B4B2B3" size="10.52">
    <point x="56.5" y="3.5" pressure="0.91"/>
    <point x="54.88" y="5.57" pressure="0.91"/>
  </stroke>
  <stroke id="539" atlas="0" sx="1916" sy="166" w="11" h="15" x="0" y="39" layer="0" colour="#493466" size="10.52">
    <point x="0.5" y="46.5" pressure="0.91"/>
    <point x="3.13" y="46.49" pressure="0.91"/>
  </stroke>
  <stroke id="540" atlas="0" sx="1869" sy="131" w="18" h="16" x="135" y="143" layer="0" colour="#0A0907" size="10.52">
    <point x="145.5" y="150.5" pressure="0.91"/>
    <point x="142.94" y="151.08" pressure="0.91"/>
  </stroke>
  <stroke id="541" atlas="0" sx="204" sy="38" w="16" h="18" x="133" y="5" layer="0" colour="#BFA88F" size="10.52">
    <point x="141.5" y="12.5" pressure="0.91"/>
    <point x="140.47" y="14.92" pressure="0.91"/>
  </stroke>
  <stroke id="542" atlas="0" sx="882" sy="0" w="17" h="18" x="69" y="200" layer="0" colour="#9E3725" size="10.52">
    <point x="76.5" y="210.5" pressure="0.91"/>
    <point x="77.75" y="208.19" pressure="0.91"/>
  </stroke>
  <stroke id="543" atlas="0" sx="1888" sy="131" w="18" h="16" x="242" y="40" layer="0" colour="#644633" size="10.52">
    <point x="249.5" y="48.5" pressure="0.91"/>
    <point x="251.94" y="47.53" pressure="0.91"/>
  </stroke>
  <stroke id="544" atlas="0" sx="1907" sy="131" w="18" h="16" x="39" y="0" layer="0" colour="#9F9D9D" size="10.52">
    <point x="49.5" y="7.5" pressure="0.91"/>
    <point x="46.9" y="7.9" pressure="0.91"/>
  </stroke>
  <stroke id="545" atlas="0" sx="1926" sy="131" w="18" h="16" x="74" y="39" layer="0" colour="#B1AC9F" size="10.52">
    <point x="84.5" y="46.5" pressure="0.91"/>
    <point x="82.01" y="47.34" pressure="0.91"/>
  </stroke>
  <stroke id="546" atlas="0" sx="221" sy="38" w="16" h="18" x="266" y="25" layer="0" colour="#928B82" size="10.52">
    <point x="274.5" y="32.5" pressure="0.91"/>
    <point x="273.84" y="35.05" pressure="0.91"/>
  </stroke>
  <stroke id="547" atlas="0" sx="1945" sy="131" w="18" h="16" x="176" y="86" layer="0" colour="#EBDFDB" size="10.52">
    <point x="186.5" y="93.5" pressure="0.91"/>
    <point x="184.07" y="94.5" pressure="0.91"/>
  </stroke>
  <stroke id="548" atlas="0" sx="900" sy="0" w="17" h="18" x="89" y="168" layer="0" colour="#EC883C" size="10.52">
    <point x="98.5" y="178.5" pressure="0.91"/>
    <point x="97.06" y="176.3" pressure="0.91"/>
  </stroke>
  <stroke id="549" atlas="0" sx="1819" sy="95" w="17" h="17" x="176" y="66" layer="0" colour="#C2B7AF" size="10.52">
    <point x="185.5" y="73.5" pressure="0.91"/>
    <point x="183.79" y="75.5" pressure="0.91"/>
  </stroke>
  <stroke id="550" atlas="0" sx="1095" sy="166" w="18" h="15" x="243" y="201" layer="0" colour="#000000" size="10.52">
    <point x="253.5" y="208.5" pressure="0.91"/>
    <point x="250.87" y="208.41" pressure="0.91"/>
  </stroke>
  <stroke id="551" atlas="0" sx="238" sy="38" w="16" h="18" x="252" y="2" layer="0" colour="#412101" size="10.52">
    <point x="260.5" y="12.5" pressure="0.91"/>
    <point x="260.14" y="9.9" pressure="0.91"/>
  </stroke>
  <stroke id="552" atlas="0" sx="918" sy="0" w="17" h="18" x="63" y="19" layer="0" colour="#CFC0BA" size="10.52">
    <point x="70.5" y="26.5" pressure="0.91"/>
    <point x="71.74" y="28.82" pressure="0.91"/>
  </stroke>
  <stroke id="553" atlas="0" sx="1964" sy="131" w="18" h="16" x="212" y="48" layer="0" colour="#E0D0CB" size="10.52">
    <point x="222.5" y="56.5" pressure="0.91"/>
    <point x="220.06" y="55.52" pressure="0.91"/>
  </stroke>
  <stroke id="554" atlas="0" sx="255" sy="38" w="16" h="18" x="194" y="181" layer="0" colour="#EB9146" size="10.52">
    <point x="201.5" y="188.5" pressure="0.91"/>
    <point x="202.32" y="191.0" pressure="0.91"/>
  </stroke>
  <stroke id="555" atlas="0" sx="1837" sy="95" w="17" h="17" x="172" y="198" layer="0" colour="#E16A35" size="10.52">
    <point x="181.5" y="207.5" pressure="0.91"/>
    <point x="179.73" y="205.56" pressure="0.91"/>
  </stroke>
  <stroke id="556" atlas="0" sx="1855" sy="95" w="17" h="17" x="196" y="82" layer="0" colour="#D9CEC4" size="10.52">
    <point x="205.5" y="89.5" pressure="0.91"/>
    <point x="203.65" y="91.37" pressure="0.91"/>
  </stroke>
  <stroke id="557" atlas="0" sx="1873" sy="95" w="17" h="17" x="150" y="107" layer="0" colour="#2F221E" size="10.52">
    <point x="157.5" y="116.5" pressure="0.91"/>
    <point x="159.61" y="114.93" pressure="0.91"/>
  </stroke>
  <stroke id="558" atlas="0" sx="272" sy="38" w="16" h="18" x="294" y="14" layer="0" colour="#989291" size="10.52">
    <point x="302.5" y="24.5" pressure="0.91"/>
    <point x="301.77" y="21.97" pressure="0.91"/>
  </stroke>
  <stroke id="559" atlas="0" sx="1628" sy="57" w="15" h="18" x="250" y="77" layer="0" colour="#20201C" size="10.52">
    <point x="257.5" y="87.5" pressure="0.91"/>
    <point x="257.58" y="84.87" pressure="0.91"/>
  </stroke>
  <stroke id="560" atlas="0" sx="1644" sy="57" w="15" h="18" x="199" y="100" layer="0" colour="#D2C6C5" size="10.52">
    <point x="206.5" y="107.5" pressure="0.91"/>
    <point x="206.56" y="110.13" pressure="0.91"/>
  </stroke>
  <stroke id="561" atlas="0" sx="289" sy="38" w="16" h="18" x="147" y="180" layer="0" colour="#9B6060" size="10.52">
    <point x="155.5" y="190.5" pressure="0.91"/>
    <point x="154.55" y="188.05" pressure="0.91"/>
  </stroke>
  <stroke id="562" atlas="0" sx="306" sy="38" w="16" h="18" x="181" y="199" layer="0" colour="#EF9D3C" size="10.52">
    <point x="189.5" y="206.5" pressure="0.91"/>
    <point x="189.18" y="209.11" pressure="0.91"/>
  </stroke>
  <stroke id="563" atlas="0" sx="323" sy="38" w="16" h="18" x="24" y="3" layer="0" colour="#BAB5AE" size="10.52">
    <point x="31.5" y="10.5" pressure="0.91"/>
    <point x="32.01" y="13.08" pressure="0.91"/>
  </stroke>
  <stroke id="564" atlas="0" sx="1983" sy="131" w="18" h="16" x="119" y="2" layer="0" colour="#9E9490" size="10.52">
    <point x="126.5" y="10.5" pressure="0.91"/>
    <point x="128.87" y="9.35" pressure="0.91"/>
  </stroke>
  <stroke id="565" atlas="0" sx="936" sy="0" w="17" h="18" x="59" y="4" layer="0" colour="#A39C98" size="10.52">
    <point x="68.5" y="14.5" pressure="0.91"/>
    <point x="67.04" y="12.31" pressure="0.91"/>
  </stroke>
  <stroke id="566" atlas="0" sx="2002" sy="131" w="18" h="16" x="120" y="153" layer="0" colour="#BBB3B6" size="10.52">
    <point x="127.5" y="160.5" pressure="0.91"/>
    <point x="130.12" y="160.75" pressure="0.91"/>
  </stroke>
  <stroke id="567" atlas="0" sx="340" sy="38" w="16" h="18" x="1" y="125" layer="0" colour="#B6A8AD" size="10.52">
    <point x="9.5" y="135.5" pressure="0.91"/>
    <point x="9.24" y="132.88" pressure="0.91"/>
  </stroke>
  <stroke id="568" atlas="0" sx="2021" sy="131" w="18" h="16" x="211" y="15" layer="0" colour="#ACA59E" size="10.52">
    <point x="218.5" y="22.5" pressure="0.91"/>
    <point x="221.07" y="23.04" pressure="0.91"/>
  </stroke>
  <stroke id="569" atlas="0" sx="1891" sy="95" w="17" h="17" x="204" y="90" layer="0" colour="#D9D1C5" size="10.52">
    <point x="211.5" y="97.5" pressure="0.91"/>
    <point x="213.26" y="99.46" pressure="0.91"/>
  </stroke>
  <stroke id="570" atlas="0" sx="1909" sy="95" w="17" h="17" x="194" y="95" layer="0" colour="#F4E8E4" size="10.52">
    <point x="201.5" y="104.5" pressure="0.91"/>
    <point x="203.39" y="102.68" pressure="0.91"/>
  </stroke>
  <stroke id="571" atlas="0" sx="1660" sy="57" w="15" h="18" x="59" y="26" layer="0" colour="#A8A395" size="10.52">
    <point x="66.5" y="33.5" pressure="0.91"/>
    <point x="66.37" y="36.13" pressure="0.91"/>
  </stroke>
  <stroke id="572" atlas="0" sx="1676" sy="57" w="15" h="18" x="54" y="158" layer="0" colour="#CC5B4B" size="10.52">
    <point x="61.5" y="168.5" pressure="0.91"/>
    <point x="61.51" y="165.87" pressure="0.91"/>
  </stroke>
  <stroke id="573" atlas="0" sx="275" sy="183" w="16" h="13" x="167" y="227" layer="0" colour="#B6582B" size="10.52">
    <point x="174.5" y="237.5" pressure="0.91"/>
    <point x="175.03" y="234.92" pressure="0.91"/>
  </stroke>
  <stroke id="574" atlas="0" sx="357" sy="38" w="16" h="18" x="227" y="176" layer="0" colour="#0A0808" size="10.52">
    <point x="234.5" y="186.5" pressure="0.91"/>
    <point x="235.37" y="184.02" pressure="0.91"/>
  </stroke>
  <stroke id="575" atlas="0" sx="954" sy="0" w="17" h="18" x="53" y="134" layer="0" colour="#C27554" size="10.52">
    <point x="62.5" y="141.5" pressure="0.91"/>
    <point x="61.1" y="143.73" pressure="0.91"/>
  </stroke>
  <stroke id="576" atlas="0" sx="1114" sy="166" w="18" h="15" x="247" y="195" layer="0" colour="#010101" size="10.52">
    <point x="254.5" y="202.5" pressure="0.91"/>
    <point x="257.13" y="202.5" pressure="0.91"/>
  </stroke>
  <stroke id="577" atlas="0" sx="1692" sy="57" w="15" h="18" x="200" y="171" layer="0" colour="#C2572B" size="10.52">
    <point x="207.5" y="181.5" pressure="0.91"/>
    <point x="207.47" y="178.87" pressure="0.91"/>
  </stroke>
  <stroke id="578" atlas="0" sx="972" sy="0" w="17" h="18" x="10" y="93" layer="0" colour="#6F1E37" size="10.52">
    <point x="19.5" y="103.5" pressure="0.91"/>
    <point x="18.13" y="101.25" pressure="0.91"/>
  </stroke>
  <stroke id="579" atlas="0" sx="39" sy="131" w="11" h="17" x="309" y="48" layer="0" colour="#878789" size="10.52">
    <point x="318.5" y="57.5" pressure="0.91"/>
    <point x="316.84" y="55.46" pressure="0.91"/>
  </stroke>
  <stroke id="580" atlas="0" sx="1927" sy="95" w="17" h="17" x="207" y="38" layer="0" colour="#B7B1A8" size="10.52">
    <point x="214.5" y="47.5" pressure="0.91"/>
    <point x="216.13" y="45.43" pressure="0.91"/>
  </stroke>
  <stroke id="581" atlas="0" sx="0" sy="149" w="18" h="16" x="257" y="206" layer="0" colour="#45413D" size="10.52">
    <point x="267.5" y="214.5" pressure="0.91"/>
    <point x="264.99" y="213.72" pressure="0.91"/>
  </stroke>
  <stroke id="582" atlas="0" sx="1199" sy="76" w="18" h="17" x="178" y="150" layer="0" colour="#6B5255" size="10.52">
    <point x="185.5" y="159.5" pressure="0.91"/>
    <point x="187.78" y="158.19" pressure="0.91"/>
  </stroke>
  <stroke id="583" atlas="0" sx="1218" sy="76" w="18" h="17" x="156" y="158" layer="0" colour="#393437" size="10.52">
    <point x="163.5" y="167.5" pressure="0.91"/>
    <point x="165.79" y="166.2" pressure="0.91"/>
  </stroke>
  <stroke id="584" atlas="0" sx="374" sy="38" w="16" h="18" x="71" y="58" layer="0" colour="#DDD2CC" size="10.52">
    <point x="78.5" y="65.5" pressure="0.91"/>
    <point x="79.36" y="67.99" pressure="0.91"/>
  </stroke>
  <stroke id="585" atlas="0" sx="1945" sy="95" w="17" h="17" x="36" y="70" layer="0" colour="#AFA19E" size="10.52">
    <point x="45.5" y="77.5" pressure="0.91"/>
    <point x="43.67" y="79.39" pressure="0.91"/>
  </stroke>
  <stroke id="586" atlas="0" sx="1963" sy="95" w="17" h="17" x="76" y="81" layer="0" colour="#D8D2CE" size="10.52">
    <point x="85.5" y="88.5" pressure="0.91"/>
    <point x="83.64" y="90.36" pressure="0.91"/>
  </stroke>
  <stroke id="587" atlas="0" sx="990" sy="0" w="17" h="18" x="80" y="97" layer="0" colour="#332D32" size="10.52">
    <point x="87.5" y="107.5" pressure="0.91"/>
    <point x="88.87" y="105.26" pressure="0.91"/>
  </stroke>
  <stroke id="588" atlas="0" sx="19" sy="149" w="18" h="16" x="201" y="6" layer="0" colour="#D6CFC5" size="10.52">
    <point x="211.5" y="13.5" pressure="0.91"/>
    <point x="209.04" y="14.43" pressure="0.91"/>
  </stroke>
  <stroke id="589" atlas="0" sx="38" sy="149" w="18" h="16" x="158" y="76" layer="0" colour="#817559" size="10.52">
    <point x="168.5" y="83.5" pressure="0.91"/>
    <point x="166.0" y="84.31" pressure="0.91"/>
  </stroke>
  <stroke id="590" atlas="0" sx="1237" sy="76" w="18" h="17" x="100" y="120" layer="0" colour="#2F2116" size="10.52">
    <point x="110.5" y="127.5" pressure="0.91"/>
    <point x="108.3" y="128.94" pressure="0.91"/>
  </stroke>
  <stroke id="591" atlas="0" sx="209" sy="166" w="17" h="16" x="4" y="0" layer="0" colour="#1A1030" size="10.52">
    <point x="13.5" y="6.5" pressure="0.91"/>
    <point x="11.9" y="8.59" pressure="0.91"/>
  </stroke>
  <stroke id="592" atlas="0" sx="1133" sy="166" w="18" h="15" x="175" y="225" layer="0" colour="#6B5252" size="10.52">
    <point x="182.5" y="232.5" pressure="0.91"/>
    <point x="185.06" y="233.12" pressure="0.91"/>
  </stroke>
  <stroke id="593" atlas="0" sx="1963" sy="166" w="9" h="15" x="311" y="159" layer="0" colour="#807576" size="10.52">
    <point x="318.5" y="166.5" pressure="0.91"/>
    <point x="319.99" y="166.34" pressure="0.91"/>
  </stroke>
  <stroke id="594" atlas="0" sx="57" sy="149" w="18" h="16" x="89" y="101" layer="0" colour="#292A23" size="10.52">
    <point x="99.5" y="109.5" pressure="0.91"/>
    <point x="96.93" y="108.93" pressure="0.91"/>
  </stroke>
  <stroke id="595" atlas="0" sx="76" sy="149" w="18" h="16" x="198" y="139" layer="0" colour="#BAB4B6" size="10.52">
    <point x="205.5" y="146.5" pressure="0.91"/>
    <point x="208.06" y="147.1" pressure="0.91"/>
  </stroke>
  <stroke id="596" atlas="0" sx="1982" sy="166" w="18" h="14" x="68" y="0" layer="0" colour="#8F8883" size="10.52">
    <point x="78.5" y="5.5" pressure="0.91"/>
    <point x="76.01" y="6.36" pressure="0.91"/>
  </stroke>
  <stroke id="597" atlas="0" sx="71" sy="211" w="18" h="8" x="98" y="232" layer="0" colour="#6F498E" size="10.52">
    <point x="105.5" y="239.5" pressure="0.91"/>
    <point x="107.85" y="239.99" pressure="0.91"/>
  </stroke>
  <stroke id="598" atlas="0" sx="1981" sy="95" w="17" h="17" x="51" y="36" layer="0" colour="#C2B1AC" size="10.52">
    <point x="58.5" y="45.5" pressure="0.91"/>
    <point x="60.26" y="43.55" pressure="0.91"/>
  </stroke>
  <stroke id="599" atlas="0" sx="364" sy="183" w="18" h="12" x="182" y="228" layer="0" colour="#8D5A50" size="10.52">
    <point x="189.5" y="235.5" pressure="0.91"/>
    <point x="192.13" y="235.47" pressure="0.91"/>
  </stroke>
  <stroke id="600" atlas="0" sx="541" sy="76" w="11" h="18" x="309" y="96" layer="0" colour="#A69F9C" size="10.52">
    <point x="318.5" y="106.5" pressure="0.91"/>
    <point x="317.07" y="104.29" pressure="0.91"/>
  </stroke>
  <stroke id="601" atlas="0" sx="391" sy="38" w="16" h="18" x="275" y="144" layer="0" colour="#8B867B" size="10.52">
    <point x="283.5" y="151.5" pressure="0.91"/>
    <point x="283.3" y="154.12" pressure="0.91"/>
  </stroke>
  <stroke id="602" atlas="0" sx="1008" sy="0" w="17" h="18" x="260" y="120" layer="0" colour="#D5D3DB" size="10.52">
    <point x="267.5" y="127.5" pressure="0.91"/>
    <point x="268.67" y="129.86" pressure="0.91"/>
  </stroke>
  <stroke id="603" atlas="0" sx="408" sy="38" w="16" h="18" x="207" y="107" layer="0" colour="#B1A9A7" size="10.52">
    <point x="215.5" y="117.5" pressure="0.91"/>
    <point x="214.97" y="114.92" pressure="0.91"/>
  </stroke>
  <stroke id="604" atlas="0" sx="1708" sy="57" w="15" h="18" x="263" y="66" layer="0" colour="#615237" size="10.52">
    <point x="270.5" y="73.5" pressure="0.91"/>
    <point x="270.64" y="76.13" pressure="0.91"/>
  </stroke>
  <stroke id="605" atlas="0" sx="1724" sy="57" w="15" h="18" x="5" y="158" layer="0" colour="#9D133E" size="10.52">
    <point x="12.5" y="168.5" pressure="0.91"/>
    <point x="12.59" y="165.87" pressure="0.91"/>
  </stroke>
  <stroke id="606" atlas="0" sx="1740" sy="57" w="15" h="18" x="254" y="87" layer="0" colour="#000000" size="10.52">
    <point x="261.5" y="97.5" pressure="0.91"/>
    <point x="261.44" y="94.87" pressure="0.91"/>
  </stroke>
  <stroke id="607" atlas="0" sx="95" sy="149" w="18" h="16" x="49" y="52" layer="0" colour="#A39E95" size="10.52">
    <point x="59.5" y="59.5" pressure="0.91"/>
    <point x="56.9" y="59.92" pressure="0.91"/>
  </stroke>
  <stroke id="608" atlas="0" sx="1999" sy="95" w="17" h="17" x="88" y="127" layer="0" colour="#C5C1C1" size="10.52">
    <point x="95.5" y="134.5" pressure="0.91"/>
    <point x="97.48" y="136.23" pressure="0.91"/>
  </stroke>
  <stroke id="609" atlas="0" sx="215" sy="198" w="16" h="11" x="41" y="0" layer="0" colour="#949292" size="10.52">
    <point x="49.5" y="0.5" pressure="0.91"/>
    <point x="49.09" y="3.1" pressure="0.91"/>
  </stroke>
  <stroke id="610" atlas="0" sx="78" sy="183" w="18" h="13" x="231" y="227" layer="0" colour="#000000" size="10.52">
    <point x="238.5" y="235.5" pressure="0.91"/>
    <point x="241.12" y="235.32" pressure="0.91"/>
  </stroke>
  <stroke id="611" atlas="0" sx="1152" sy="166" w="18" h="15" x="57" y="224" layer="0" colour="#F14038" size="10.52">
    <point x="64.5" y="231.5" pressure="0.91"/>
    <point x="67.13" y="231.42" pressure="0.91"/>
  </stroke>
  <stroke id="612" atlas="0" sx="2017" sy="95" w="17" h="17" x="176" y="41" layer="0" colour="#594E23" size="10.52">
    <point x="183.5" y="48.5" pressure="0.91"/>
    <point x="185.17" y="50.53" pressure="0.91"/>
  </stroke>
  <stroke id="613" atlas="0" sx="425" sy="38" w="16" h="18" x="12" y="133" layer="0" colour="#988886" size="10.52">
    <point x="19.5" y="140.5" pressure="0.91"/>
    <point x="19.9" y="143.1" pressure="0.91"/>
  </stroke>
  <stroke id="614" atlas="0" sx="1962" sy="113" w="16" h="17" x="132" y="223" layer="0" colour="#9F341B" size="10.52">
    <point x="139.5" y="233.5" pressure="0.91"/>
    <point x="139.81" y="230.89" pressure="0.91"/>
  </stroke>
  <stroke id="615" atlas="0" sx="90" sy="211" w="18" h="8" x="80" y="232" layer="0" colour="#A663A8" size="10.52">
    <point x="87.5" y="239.5" pressure="0.91"/>
    <point x="90.1" y="239.89" pressure="0.91"/>
  </stroke>
  <stroke id="616" atlas="0" sx="442" sy="38" w="16" h="18" x="0" y="116" layer="0" colour="#B8ABB2" size="10.52">
    <point x="8.5" y="126.5" pressure="0.91"/>
    <point x="8.33" y="123.88" pressure="0.91"/>
  </stroke>
  <stroke id="617" atlas="0" sx="114" sy="149" w="18" h="16" x="34" y="24" layer="0" colour="#CBC2B6" size="10.52">
    <point x="41.5" y="31.5" pressure="0.91"/>
    <point x="43.86" y="32.66" pressure="0.91"/>
  </stroke>
  <stroke id="618" atlas="0" sx="459" sy="38" w="16" h="18" x="47" y="162" layer="0" colour="#D54C55" size="10.52">
    <point x="54.5" y="169.5" pressure="0.91"/>
    <point x="55.02" y="172.08" pressure="0.91"/>
  </stroke>
  <stroke id="619" atlas="0" sx="476" sy="38" w="16" h="18" x="128" y="206" layer="0" colour="#C37E38" size="10.52">
    <point x="136.5" y="216.5" pressure="0.91"/>
    <point x="136.33" y="213.88" pressure="0.91"/>
  </stroke>
  <stroke id="620" atlas="0" sx="1026" sy="0" w="17" h="18" x="228" y="141" layer="0" colour="#B7ADA9" size="10.52">
    <point x="235.5" y="151.5" pressure="0.91"/>
    <point x="236.9" y="149.27" pressure="0.91"/>
  </stroke>
  <stroke id="621" atlas="0" sx="493" sy="38" w="16" h="18" x="0" y="181" layer="0" colour="#A73921" size="10.52">
    <point x="8.5" y="191.5" pressure="0.91"/>
    <point x="7.28" y="189.17" pressure="0.91"/>
  </stroke>
  <stroke id="622" atlas="0" sx="133" sy="149" w="18" h="16" x="146" y="176" layer="0" colour="#2A1417" size="10.52">
    <point x="156.5" y="184.5" pressure="0.91"/>
    <point x="154.0" y="183.67" pressure="0.91"/>
  </stroke>
  <stroke id="623" atlas="0" sx="152" sy="149" w="18" h="16" x="106" y="36" layer="0" colour="#937244" size="10.52">
    <point x="113.5" y="43.5" pressure="0.91"/>
    <point x="116.06" y="44.1" pressure="0.91"/>
  </stroke>
  <stroke id="624" atlas="0" sx="510" sy="38" w="16" h="18" x="291" y="71" layer="0" colour="#C3BEBB" size="10.52">
    <point x="299.5" y="81.5" pressure="0.91"/>
    <point x="298.49" y="79.07" pressure="0.91"/>
  </stroke>
  <stroke id="625" atlas="0" sx="69" sy="183" w="8" h="14" x="312" y="226" layer="0" colour="#101010" size="10.52">
    <point x="319.5" y="233.5" pressure="0.91"/>
    <point x="319.99" y="233.5" pressure="0.91"/>
  </stroke>
  <stroke id="626" atlas="0" sx="479" sy="76" w="12" h="18" x="0" y="139" layer="0" colour="#961A39" size="10.52">
    <point x="2.5" y="146.5" pressure="0.91"/>
    <point x="3.98" y="148.67" pressure="0.91"/>
  </stroke>
  <stroke id="627" atlas="0" sx="527" sy="38" w="16" h="18" x="262" y="7" layer="0" colour="#432A1E" size="10.52">
    <point x="269.5" y="14.5" pressure="0.91"/>
    <point x="270.37" y="16.98" pressure="0.91"/>
  </stroke>
  <stroke id="628" atlas="0" sx="0" sy="113" w="17" h="17" x="211" y="111" layer="0" colour="#CBC1BC" size="10.52">
    <point x="220.5" y="120.5" pressure="0.91"/>
    <point x="218.9" y="118.41" pressure="0.91"/>
  </stroke>
  <stroke id="629" atlas="0" sx="544" sy="38" w="16" h="18" x="112" y="46" layer="0" colour="#BC9D86" size="10.52">
    <point x="120.5" y="53.5" pressure="0.91"/>
    <point x="119.79" y="56.03" pressure="0.91"/>
  </stroke>
  <stroke id="630" atlas="0" sx="561" sy="38" w="16" h="18" x="76" y="103" layer="0" colour="#282529" size="10.52">
    <point x="83.5" y="113.5" pressure="0.91"/>
    <point x="83.77" y="110.88" pressure="0.91"/>
  </stroke>
  <stroke id="631" atlas="0" sx="171" sy="149" w="18" h="16" x="118" y="50" layer="0" colour="#D3A89E" size="10.52">
    <point x="125.5" y="58.5" pressure="0.91"/>
    <point x="128.1" y="58.13" pressure="0.91"/>
  </stroke>
  <stroke id="632" atlas="0" sx="1171" sy="166" w="18" h="15" x="99" y="185" layer="0" colour="#BF582E" size="10.52">
    <point x="106.5" y="192.5" pressure="0.91"/>
    <point x="109.13" y="192.56" pressure="0.91"/>
  </stroke>
  <stroke id="633" atlas="0" sx="578" sy="38" w="16" h="18" x="201" y="162" layer="0" colour="#D04837" size="10.52">
    <point x="208.5" y="172.5" pressure="0.91"/>
    <point x="209.37" y="170.02" pressure="0.91"/>
  </stroke>
  <stroke id="634" atlas="0" sx="1256" sy="76" w="18" h="17" x="201" y="58" layer="0" colour="#BFB4AC" size="10.52">
    <point x="208.5" y="65.5" pressure="0.91"/>
    <point x="210.77" y="66.83" pressure="0.91"/>
  </stroke>
  <stroke id="635" atlas="0" sx="1756" sy="57" w="15" h="18" x="228" y="34" layer="0" colour="#D8CCCB" size="10.52">
    <point x="235.5" y="41.5" pressure="0.91"/>
    <point x="235.38" y="44.13" pressure="0.91"/>
  </stroke>
  <stroke id="636" atlas="0" sx="190" sy="149" w="18" h="16" x="12" y="224" layer="0" colour="#D6A385" size="10.52">
    <point x="19.5" y="231.5" pressure="0.91"/>
    <point x="21.99" y="232.34" pressure="0.91"/>
  </stroke>
  <stroke id="637" atlas="0" sx="1044" sy="0" w="17" h="18" x="116" y="191" layer="0" colour="#D7683D" size="10.52">
    <point x="125.5" y="201.5" pressure="0.91"/>
    <point x="124.21" y="199.21" pressure="0.91"/>
  </stroke>
  <stroke id="638" atlas="0" sx="1190" sy="166" w="18" h="15" x="126" y="152" layer="0" colour="#575558" size="10.52">
    <point x="136.5" y="159.5" pressure="0.91"/>
    <point x="133.87" y="159.57" pressure="0.91"/>
  </stroke>
  <stroke id="639" atlas="0" sx="18" sy="113" w="17" h="17" x="131" y="79" layer="0" colour="#D2A89F" size="10.52">
    <point x="140.5" y="88.5" pressure="0.91"/>
    <point x="138.89" y="86.42" pressure="0.91"/>
  </stroke>
  <stroke id="640" atlas="0" sx="595" sy="38" w="16" h="18" x="235" y="4" layer="0" colour="#F2EAE1" size="10.52">
    <point x="243.5" y="14.5" pressure="0.91"/>
    <point x="243.15" y="11.89" pressure="0.91"/>
  </stroke>
  <stroke id="641" atlas="0" sx="209" sy="149" w="18" h="16" x="243" y="140" layer="0" colour="#AAA7A7" size="10.52">
    <point x="250.5" y="148.5" pressure="0.91"/>
    <point x="252.86" y="147.34" pressure="0.91"/>
  </stroke>
  <stroke id="642" atlas="0" sx="612" sy="38" w="16" h="18" x="223" y="142" layer="0" colour="#B6B2AE" size="10.52">
    <point x="230.5" y="152.5" pressure="0.91"/>
    <point x="231.63" y="150.13" pressure="0.91"/>
  </stroke>
  <stroke id="643" atlas="0" sx="629" sy="38" w="16" h="18" x="48" y="108" layer="0" colour="#9C807E" size="10.52">
    <point x="55.5" y="115.5" pressure="0.91"/>
    <point x="56.12" y="118.06" pressure="0.91"/>
  </stroke>
  <stroke id="644" atlas="0" sx="228" sy="149" w="18" h="16" x="192" y="71" layer="0" colour="#C9B7B5" size="10.52">
    <point x="202.5" y="79.5" pressure="0.91"/>
    <point x="199.96" y="78.83" pressure="0.91"/>
  </stroke>
  <stroke id="645" atlas="0" sx="646" sy="38" w="16" h="18" x="206" y="171" layer="0" colour="#C1743C" size="10.52">
    <point x="213.5" y="178.5" pressure="0.91"/>
    <point x="213.71" y="181.12" pressure="0.91"/>
  </stroke>
  <stroke id="646" atlas="0" sx="247" sy="149" w="18" h="16" x="116" y="162" layer="0" colour="#4A2112" size="10.52">
    <point x="123.5" y="169.5" pressure="0.91"/>
    <point x="125.89" y="170.59" pressure="0.91"/>
  </stroke>
  <stroke id="647" atlas="0" sx="1062" sy="0" w="17" h="18" x="144" y="74" layer="0" colour="#A27868" size="10.52">
    <point x="151.5" y="81.5" pressure="0.91"/>
    <point x="152.69" y="83.84" pressure="0.91"/>
  </stroke>
  <stroke id="648" atlas="0" sx="663" sy="38" w="16" h="18" x="187" y="182" layer="0" colour="#C93C41" size="10.52">
    <point x="194.5" y="189.5" pressure="0.91"/>
    <point x="195.05" y="192.07" pressure="0.91"/>
  </stroke>
  <stroke id="649" atlas="0" sx="680" sy="38" w="16" h="18" x="101" y="76" layer="0" colour="#F9F0F1" size="10.52">
    <point x="109.5" y="86.5" pressure="0.91"/>
    <point x="108.78" y="83.97" pressure="0.91"/>
  </stroke>
  <stroke id="650" atlas="0" sx="697" sy="38" w="16" h="18" x="82" y="221" layer="0" colour="#854D87" size="10.52">
    <point x="90.5" y="228.5" pressure="0.91"/>
    <point x="90.25" y="231.12" pressure="0.91"/>
  </stroke>
  <stroke id="651" atlas="0" sx="411" sy="76" w="13" h="18" x="0" y="43" layer="0" colour="#351E58" size="10.52">
    <point x="4.5" y="53.5" pressure="0.91"/>
    <point x="5.37" y="51.02" pressure="0.91"/>
  </stroke>
  <stroke id="652" atlas="0" sx="714" sy="38" w="16" h="18" x="1" y="10" layer="0" colour="#1B1346" size="10.52">
    <point x="9.5" y="20.5" pressure="0.91"/>
    <point x="9.07" y="17.91" pressure="0.91"/>
  </stroke>
  <stroke id="653" atlas="0" sx="36" sy="113" w="17" h="17" x="44" y="168" layer="0" colour="#D84F50" size="10.52">
    <point x="51.5" y="177.5" pressure="0.91"/>
    <point x="53.17" y="175.47" pressure="0.91"/>
  </stroke>
  <stroke id="654" atlas="0" sx="266" sy="149" w="18" h="16" x="192" y="132" layer="0" colour="#D4CCCC" size="10.52">
    <point x="199.5" y="140.5" pressure="0.91"/>
    <point x="202.12" y="140.28" pressure="0.91"/>
  </stroke>
  <stroke id="655" atlas="0" sx="1080" sy="0" w="17" h="18" x="234" y="34" layer="0" colour="#ECE7EB" size="10.52">
    <point x="241.5" y="44.5" pressure="0.91"/>
    <point x="242.75" y="42.19" pressure="0.91"/>
  </stroke>
  <stroke id="656" atlas="0" sx="731" sy="38" w="16" h="18" x="6" y="60" layer="0" colour="#39195C" size="10.52">
    <point x="14.5" y="70.5" pressure="0.91"/>
    <point x="14.19" y="67.89" pressure="0.91"/>
  </stroke>
  <stroke id="657" atlas="0" sx="54" sy="113" w="17" h="17" x="148" y="203" layer="0" colour="#9B876E" size="10.52">
    <point x="157.5" y="210.5" pressure="0.91"/>
    <point x="155.93" y="212.61" pressure="0.91"/>
  </stroke>
  <stroke id="658" atlas="0" sx="72" sy="113" w="17" h="17" x="271" y="202" layer="0" colour="#1B1B1B" size="10.52">
    <point x="280.5" y="211.5" pressure="0.91"/>
    <point x="278.44" y="209.87" pressure="0.91"/>
  </stroke>
  <stroke id="659" atlas="0" sx="90" sy="113" w="17" h="17" x="218" y="86" layer="0" colour="#E7D9D0" size="10.52">
    <point x="225.5" y="95.5" pressure="0.91"/>
    <point x="227.38" y="93.66" pressure="0.91"/>
  </stroke>
  <stroke id="660" atlas="0" sx="748" sy="38" w="16" h="18" x="159" y="54" layer="0" colour="#644F33" size="10.52">
    <point x="167.5" y="64.5" pressure="0.91"/>
    <point x="166.69" y="62.0" pressure="0.91"/>
  </stroke>
  <stroke id="661" atlas="0" sx="765" sy="38" w="16" h="18" x="159" y="34" layer="0" colour="#38260E" size="10.52">
    <point x="166.5" y="44.5" pressure="0.91"/>
    <point x="167.32" y="42.0" pressure="0.91"/>
  </stroke>
  <stroke id="662" atlas="0" sx="782" sy="38" w="16" h="18" x="303" y="220" layer="0" colour="#141414" size="10.52">
    <point x="311.5" y="230.5" pressure="0.91"/>
    <point x="311.32" y="227.88" pressure="0.91"/>
  </stroke>
  <stroke id="663" atlas="0" sx="242" sy="211" w="12" h="8" x="0" y="232" layer="0" colour="#B5A6AA" size="10.52">
    <point x="2.5" y="239.5" pressure="0.91"/>
    <point x="4.15" y="239.99" pressure="0.91"/>
  </stroke>
  <stroke id="664" atlas="0" sx="799" sy="38" w="16" h="18" x="73" y="222" layer="0" colour="#D9813A" size="10.52">
    <point x="80.5" y="229.5" pressure="0.91"/>
    <point x="80.74" y="232.12" pressure="0.91"/>
  </stroke>
  <stroke id="665" atlas="0" sx="285" sy="149" w="18" h="16" x="115" y="108" layer="0" colour="#766055" size="10.52">
    <point x="122.5" y="115.5" pressure="0.91"/>
    <point x="124.96" y="116.43" pressure="0.91"/>
  </stroke>
  <stroke id="666" atlas="0" sx="108" sy="113" w="17" h="17" x="162" y="16" layer="0" colour="#99964E" size="10.52">
    <point x="169.5" y="23.5" pressure="0.91"/>
    <point x="171.63" y="25.05" pressure="0.91"/>
  </stroke>
  <stroke id="667" atlas="0" sx="1098" sy="0" w="17" h="18" x="17" y="48" layer="0" colour="#0C0523" size="10.52">
    <point x="24.5" y="55.5" pressure="0.91"/>
    <point x="25.89" y="57.73" pressure="0.91"/>
  </stroke>
  <stroke id="668" atlas="0" sx="126" sy="113" w="17" h="17" x="109" y="186" layer="0" colour="#EE8446" size="10.52">
    <point x="118.5" y="195.5" pressure="0.91"/>
    <point x="116.88" y="193.43" pressure="0.91"/>
  </stroke>
  <stroke id="669" atlas="0" sx="1275" sy="76" w="18" h="17" x="85" y="18" layer="0" colour="#D5CEC5" size="10.52">
    <point x="92.5" y="25.5" pressure="0.91"/>
    <point x="94.83" y="26.71" pressure="0.91"/>
  </stroke>
  <stroke id="670" atlas="0" sx="1209" sy="166" w="18" h="15" x="237" y="201" layer="0" colour="#000000" size="10.52">
    <point x="247.5" y="208.5" pressure="0.91"/>
    <point x="244.87" y="208.63" pressure="0.91"/>
  </stroke>
  <stroke id="671" atlas="0" sx="51" sy="131" w="11" h="17" x="0" y="223" layer="0" colour="#D8CBD4" size="10.52">
    <point x="1.5" y="232.5" pressure="0.91"/>
    <point x="3.27" y="230.55" pressure="0.91"/>
  </stroke>
  <stroke id="672" atlas="0" sx="304" sy="149" w="18" h="16" x="194" y="7" layer="0" colour="#ECDAD8" size="10.52">
    <point x="204.5" y="14.5" pressure="0.91"/>
    <point x="201.95" y="15.15" pressure="0.91"/>
  </stroke>
  <stroke id="673" atlas="0" sx="1772" sy="57" w="15" h="18" x="205" y="29" layer="0" colour="#D6CEC3" size="10.52">
    <point x="212.5" y="39.5" pressure="0.91"/>
    <point x="212.42" y="36.87" pressure="0.91"/>
  </stroke>
  <stroke id="674" atlas="0" sx="816" sy="38" w="16" h="18" x="150" y="123" layer="0" colour="#000000" size="10.52">
    <point x="157.5" y="133.5" pressure="0.91"/>
    <point x="158.36" y="131.01" pressure="0.91"/>
  </stroke>
  <stroke id="675" atlas="0" sx="144" sy="113" w="17" h="17" x="75" y="91" layer="0" colour="#A29DA3" size="10.52">
    <point x="82.5" y="100.5" pressure="0.91"/>
    <point x="84.12" y="98.43" pressure="0.91"/>
  </stroke>
  <stroke id="676" atlas="0" sx="1294" sy="76" w="18" h="17" x="250" y="130" layer="0" colour="#65605E" size="10.52">
    <point x="257.5" y="139.5" pressure="0.91"/>
    <point x="259.85" y="138.32" pressure="0.91"/>
  </stroke>
  <stroke id="677" atlas="0" sx="162" sy="113" w="17" h="17" x="162" y="82" layer="0" colour="#CEC2C1" size="10.52">
    <point x="171.5" y="89.5" pressure="0.91"/>
    <point x="169.69" y="91.41" pressure="0.91"/>
  </stroke>
  <stroke id="678" atlas="0" sx="1313" sy="76" w="18" h="17" x="150" y="157" layer="0" colour="#878284" size="10.52">
    <point x="157.5" y="166.5" pressure="0.91"/>
    <point x="159.69" y="165.04" pressure="0.91"/>
  </stroke>
  <stroke id="679" atlas="0" sx="1116" sy="0" w="17" h="18" x="297" y="145" layer="0" colour="#A99E9C" size="10.52">
    <point x="304.5" y="155.5" pressure="0.91"/>
    <point x="305.67" y="153.14" pressure="0.91"/>
  </stroke>
  <stroke id="680" atlas="0" sx="833" sy="38" w="16" h="18" x="67" y="26" layer="0" colour="#D6CCC0" size="10.52">
    <point x="74.5" y="33.5" pressure="0.91"/>
    <point x="75.41" y="35.97" pressure="0.91"/>
  </stroke>
  <stroke id="681" atlas="0" sx="1332" sy="76" w="18" h="17" x="73" y="112" layer="0" colour="#685F65" size="10.52">
    <point x="83.5" y="121.5" pressure="0.91"/>
    <point x="81.18" y="120.27" pressure="0.91"/>
  </stroke>
  <stroke id="682" atlas="0" sx="850" sy="38" w="16" h="18" x="220" y="221" layer="0" colour="#6F645D" size="10.52">
    <point x="228.5" y="228.5" pressure="0.91"/>
    <point x="227.86" y="231.05" pressure="0.91"/>
  </stroke>
  <stroke id="683" atlas="0" sx="867" sy="38" w="16" h="18" x="13" y="35" layer="0" colour="#716E62" size="10.52">
    <point x="20.5" y="42.5" pressure="0.91"/>
    <point x="21.48" y="44.94" pressure="0.91"/>
  </stroke>
  <stroke id="684" atlas="0" sx="1134" sy="0" w="17" h="18" x="174" y="21" layer="0" colour="#816F66" size="10.52">
    <point x="181.5" y="28.5" pressure="0.91"/>
    <point x="182.96" y="30.69" pressure="0.91"/>
  </stroke>
  <stroke id="685" atlas="0" sx="180" sy="113" w="17" h="17" x="164" y="203" layer="0" colour="#A16533" size="10.52">
    <point x="173.5" y="210.5" pressure="0.91"/>
    <point x="171.52" y="212.23" pressure="0.91"/>
  </stroke>
  <stroke id="686" atlas="0" sx="1228" sy="166" w="18" h="15" x="176" y="0" layer="0" colour="#BAB2B0" size="10.52">
    <point x="183.5" y="7.5" pressure="0.91"/>
    <point x="185.79" y="6.21" pressure="0.91"/>
  </stroke>
  <stroke id="687" atlas="0" sx="198" sy="113" w="17" h="17" x="188" y="116" layer="0" colour="#C3BBBB" size="10.52">
    <point x="197.5" y="123.5" pressure="0.91"/>
    <point x="195.59" y="125.3" pressure="0.91"/>
  </stroke>
  <stroke id="688" atlas="0" sx="1152" sy="0" w="17" h="18" x="125" y="221" layer="0" colour="#FB6452" size="10.52">
    <point x="132.5" y="228.5" pressure="0.91"/>
    <point x="133.72" y="230.83" pressure="0.91"/>
  </stroke>
  <stroke id="689" atlas="0" sx="216" sy="113" w="17" h="17" x="123" y="48" layer="0" colour="#C8BA99" size="10.52">
    <point x="130.5" y="55.5" pressure="0.91"/>
    <point x="132.25" y="57.46" pressure="0.91"/>
  </stroke>
  <stroke id="690" atlas="0" sx="323" sy="149" w="18" h="16" x="138" y="31" layer="0" colour="#C2B27A" size="10.52">
    <point x="145.5" y="38.5" pressure="0.91"/>
    <point x="147.94" y="39.48" pressure="0.91"/>
  </stroke>
  <stroke id="691" atlas="0" sx="342" sy="149" w="18" h="16" x="96" y="217" layer="0" colour="#634683" size="10.52">
    <point x="106.5" y="225.5" pressure="0.91"/>
    <point x="103.9" y="225.12" pressure="0.91"/>
  </stroke>
  <stroke id="692" atlas="0" sx="212" sy="211" w="15" h="8" x="60" y="0" layer="0" colour="#C5C1BF" size="10.52">
    <point x="67.5" y="0.5" pressure="0.91"/>
    <point x="67.38" y="0.0" pressure="0.91"/>
  </stroke>
  <stroke id="693" atlas="0" sx="227" sy="166" w="17" h="16" x="171" y="0" layer="0" colour="#E6DBDD" size="10.52">
    <point x="178.5" y="8.5" pressure="0.91"/>
    <point x="180.57" y="6.87" pressure="0.91"/>
  </stroke>
  <stroke id="694" atlas="0" sx="1788" sy="57" w="15" h="18" x="76" y="203" layer="0" colour="#B77735" size="10.52">
    <point x="83.5" y="210.5" pressure="0.91"/>
    <point x="83.49" y="213.13" pressure="0.91"/>
  </stroke>
  <stroke id="695" atlas="0" sx="234" sy="113" w="17" h="17" x="246" y="165" layer="0" colour="#514440" size="10.52">
    <point x="253.5" y="172.5" pressure="0.91"/>
    <point x="255.58" y="174.11" pressure="0.91"/>
  </stroke>
  <stroke id="696" atlas="0" sx="1247" sy="166" w="18" h="15" x="280" y="184" layer="0" colour="#101010" size="10.52">
    <point x="287.5" y="191.5" pressure="0.91"/>
    <point x="290.13" y="191.5" pressure="0.91"/>
  </stroke>
  <stroke id="697" atlas="0" sx="252" sy="113" w="17" h="17" x="25" y="196" layer="0" colour="#C16332" size="10.52">
    <point x="34.5" y="203.5" pressure="0.91"/>
    <point x="32.59" y="205.31" pressure="0.91"/>
  </stroke>
  <stroke id="698" atlas="0" sx="270" sy="113" w="17" h="17" x="284" y="51" layer="0" colour="#E6E0E1" size="10.52">
    <point x="293.5" y="60.5" pressure="0.91"/>
    <point x="291.92" y="58.4" pressure="0.91"/>
  </stroke>
  <stroke id="699" atlas="0" sx="884" sy="38" w="16" h="18" x="268" y="161" layer="0" colour="#3F3C3A" size="10.52">
    <point x="276.5" y="171.5" pressure="0.91"/>
    <point x="275.77" y="168.97" pressure="0.91"/>
  </stroke>
  <stroke id="700" atlas="0" sx="1351" sy="76" w="18" h="17" x="177" y="112" layer="0" colour="#CFC7C3" size="10.52">
    <point x="187.5" y="119.5" pressure="0.91"/>
    <point x="185.15" y="120.69" pressure="0.91"/>
  </stroke>
  <stroke id="701" atlas="0" sx="1804" sy="57" w="15" h="18" x="261" y="96" layer="0" colour="#27170D" size="10.52">
    <point x="268.5" y="103.5" pressure="0.91"/>
    <point x="268.56" y="106.13" pressure="0.91"/>
  </stroke>
  <stroke id="702" atlas="0" sx="361" sy="149" w="18" h="16" x="256" y="173" layer="0" colour="#000000" size="10.52">
    <point x="263.5" y="181.5" pressure="0.91"/>
    <point x="266.07" y="180.94" pressure="0.91"/>
  </stroke>
  <stroke id="703" atlas="0" sx="380" sy="149" w="18" h="16" x="238" y="171" layer="0" colour="#4A3C3E" size="10.52">
    <point x="245.5" y="179.5" pressure="0.91"/>
    <point x="248.08" y="179.0" pressure="0.91"/>
  </stroke>
  <stroke id="704" atlas="0" sx="609" sy="76" w="9" h="18" x="311" y="150" layer="0" colour="#968A88" size="10.52">
    <point x="318.5" y="160.5" pressure="0.91"/>
    <point x="319.46" y="158.05" pressure="0.91"/>
  </stroke>
  <stroke id="705" atlas="0" sx="162" sy="211" w="16" h="8" x="275" y="0" layer="0" colour="#C0B4AB" size="10.52">
    <point x="283.5" y="0.5" pressure="0.91"/>
    <point x="282.76" y="0.0" pressure="0.91"/>
  </stroke>
  <stroke id="706" atlas="0" sx="901" sy="38" w="16" h="18" x="107" y="115" layer="0" colour="#000000" size="10.52">
    <point x="115.5" y="125.5" pressure="0.91"/>
    <point x="115.09" y="122.9" pressure="0.91"/>
  </stroke>
  <stroke id="707" atlas="0" sx="152" sy="183" w="17" h="13" x="117" y="0" layer="0" colour="#B9B1AD" size="10.52">
    <point x="124.5" y="5.5" pressure="0.91"/>
    <point x="126.31" y="3.59" pressure="0.91"/>
  </stroke>
  <stroke id="708" atlas="0" sx="288" sy="113" w="17" h="17" x="138" y="127" layer="0" colour="#252109" size="10.52">
    <point x="145.5" y="136.5" pressure="0.91"/>
    <point x="147.63" y="134.95" pressure="0.91"/>
  </stroke>
  <stroke id="709" atlas="0" sx="1797" sy="166" w="17" h="15" x="296" y="0" layer="0" colour="#928682" size="10.52">
    <point x="305.5" y="7.5" pressure="0.91"/>
    <point x="303.6" y="5.68" pressure="0.91"/>
  </stroke>
  <stroke id="710" atlas="0" sx="399" sy="149" w="18" h="16" x="91" y="176" layer="0" colour="#C26939" size="10.52">
    <point x="101.5" y="183.5" pressure="0.91"/>
    <point x="99.0" y="184.32" pressure="0.91"/>
  </stroke>
  <stroke id="711" atlas="0" sx="918" sy="38" w="16" h="18" x="101" y="133" layer="0" colour="#191917" size="10.52">
    <point x="109.5" y="143.5" pressure="0.91"/>
    <point x="109.23" y="140.88" pressure="0.91"/>
  </stroke>
  <stroke id="712" atlas="0" sx="418" sy="149" w="18" h="16" x="281" y="22" layer="0" colour="#C0BAB8" size="10.52">
    <point x="291.5" y="29.5" pressure="0.91"/>
    <point x="288.89" y="29.83" pressure="0.91"/>
  </stroke>
  <stroke id="713" atlas="0" sx="437" sy="149" w="18" h="16" x="159" y="8" layer="0" colour="#C1AFA5" size="10.52">
    <point x="166.5" y="15.5" pressure="0.91"/>
    <point x="168.95" y="16.46" pressure="0.91"/>
  </stroke>
  <stroke id="714" atlas="0" sx="456" sy="149" w="18" h="16" x="123" y="113" layer="0" colour="#262213" size="10.52">
    <point x="130.5" y="120.5" pressure="0.91"/>
    <point x="133.12" y="120.75" pressure="0.91"/>
  </stroke>
  <stroke id="715" atlas="0" sx="1370" sy="76" w="18" h="17" x="123" y="123" layer="0" colour="#27170F" size="10.52">
    <point x="130.5" y="130.5" pressure="0.91"/>
    <point x="132.84" y="131.7" pressure="0.91"/>
  </stroke>
  <stroke id="716" atlas="0" sx="1389" sy="76" w="18" h="17" x="244" y="17" layer="0" colour="#836950" size="10.52">
    <point x="251.5" y="24.5" pressure="0.91"/>
    <point x="253.77" y="25.84" pressure="0.91"/>
  </stroke>
  <stroke id="717" atlas="0" sx="306" sy="113" w="17" h="17" x="44" y="176" layer="0" colour="#DB6246" size="10.52">
    <point x="51.5" y="183.5" pressure="0.91"/>
    <point x="53.49" y="185.22" pressure="0.91"/>
  </stroke>
  <stroke id="718" atlas="0" sx="1820" sy="57" w="15" h="18" x="239" y="30" layer="0" colour="#C7AE9F" size="10.52">
    <point x="246.5" y="40.5" pressure="0.91"/>
    <point x="246.45" y="37.87" pressure="0.91"/>
  </stroke>
  <stroke id="719" atlas="0" sx="935" sy="38" w="16" h="18" x="18" y="177" layer="0" colour="#9A2F2E" size="10.52">
    <point x="26.5" y="184.5" pressure="0.91"/>
    <point x="26.0" y="187.08" pressure="0.91"/>
  </stroke>
  <stroke id="720" atlas="0" sx="1170" sy="0" w="17" h="18" x="86" y="55" layer="0" colour="#B3A9A1" size="10.52">
    <point x="95.5" y="65.5" pressure="0.91"/>
    <point x="94.3" y="63.16" pressure="0.91"/>
  </stroke>
  <stroke id="721" atlas="0" sx="324" sy="113" w="17" h="17" x="283" y="208" layer="0" colour="#0C0C0C" size="10.52">
    <point x="292.5" y="217.5" pressure="0.91"/>
    <point x="290.63" y="215.66" pressure="0.91"/>
  </stroke>
  <stroke id="722" atlas="0" sx="952" sy="38" w="16" h="18" x="200" y="178" layer="0" colour="#D37A30" size="10.52">
    <point x="208.5" y="188.5" pressure="0.91"/>
    <point x="208.01" y="185.92" pressure="0.91"/>
  </stroke>
  <stroke id="723" atlas="0" sx="1862" sy="166" w="14" h="15" x="306" y="197" layer="0" colour="#161616" size="10.52">
    <point x="313.5" y="204.5" pressure="0.91"/>
    <point x="316.13" y="204.5" pressure="0.91"/>
  </stroke>
  <stroke id="724" atlas="0" sx="475" sy="149" w="18" h="16" x="281" y="172" layer="0" colour="#010101" size="10.52">
    <point x="288.5" y="180.5" pressure="0.91"/>
    <point x="291.1" y="180.09" pressure="0.91"/>
  </stroke>
  <stroke id="725" atlas="0" sx="1408" sy="76" w="18" h="17" x="219" y="11" layer="0" colour="#DFD7D1" size="10.52">
    <point x="226.5" y="18.5" pressure="0.91"/>
    <point x="228.68" y="19.97" pressure="0.91"/>
  </stroke>
  <stroke id="726" atlas="0" sx="1188" sy="0" w="17" h="18" x="176" y="193" layer="0" colour="#A32B24" size="10.52">
    <point x="185.5" y="200.5" pressure="0.91"/>
    <point x="184.15" y="202.76" pressure="0.91"/>
  </stroke>
  <stroke id="727" atlas="0" sx="969" sy="38" w="16" h="18" x="254" y="20" layer="0" colour="#503F16" size="10.52">
    <point x="261.5" y="30.5" pressure="0.91"/>
    <point x="262.4" y="28.03" pressure="0.91"/>
  </stroke>
  <stroke id="728" atlas="0" sx="986" sy="38" w="16" h="18" x="159" y="130" layer="0" colour="#000000" size="10.52">
    <point x="166.5" y="137.5" pressure="0.91"/>
    <point x="166.68" y="140.12" pressure="0.91"/>
  </stroke>
  <stroke id="729" atlas="0" sx="1003" sy="38" w="16" h="18" x="61" y="142" layer="0" colour="#FFA75F" size="10.52">
    <point x="68.5" y="152.5" pressure="0.91"/>
    <point x="68.83" y="149.89" pressure="0.91"/>
  </stroke>
  <stroke id="730" atlas="0" sx="1266" sy="166" w="18" h="15" x="288" y="199" layer="0" colour="#1D1D1D" size="10.52">
    <point x="295.5" y="206.5" pressure="0.91"/>
    <point x="298.13" y="206.5" pressure="0.91"/>
  </stroke>
  <stroke id="731" atlas="0" sx="1285" sy="166" w="18" h="15" x="187" y="70" layer="0" colour="#D6C6C2" size="10.52">
    <point x="197.5" y="77.5" pressure="0.91"/>
    <point x="194.87" y="77.52" pressure="0.91"/>
  </stroke>
  <stroke id="732" atlas="0" sx="342" sy="113" w="17" h="17" x="180" y="117" layer="0" colour="#D0C9C4" size="10.52">
    <point x="189.5" y="124.5" pressure="0.91"/>
    <point x="187.39" y="126.06" pressure="0.91"/>
  </stroke>
  <stroke id="733" atlas="0" sx="360" sy="113" w="17" h="17" x="237" y="144" layer="0" colour="#3A3837" size="10.52">
    <point x="244.5" y="153.5" pressure="0.91"/>
    <point x="246.23" y="151.52" pressure="0.91"/>
  </stroke>
  <stroke id="734" atlas="0" sx="425" sy="76" w="13" h="18" x="0" y="168" layer="0" colour="#AA1721" size="10.52">
    <point x="5.5" y="175.5" pressure="0.91"/>
    <point x="4.73" y="178.02" pressure="0.91"/>
  </stroke>
  <stroke id="735" atlas="0" sx="494" sy="149" w="18" h="16" x="165" y="24" layer="0" colour="#524D21" size="10.52">
    <point x="172.5" y="31.5" pressure="0.91"/>
    <point x="175.0" y="32.31" pressure="0.91"/>
  </stroke>
  <stroke id="736" atlas="0" sx="1020" sy="38" w="16" h="18" x="60" y="36" layer="0" colour="#D9C7C3" size="10.52">
    <point x="67.5" y="43.5" pressure="0.91"/>
    <point x="67.82" y="46.11" pressure="0.91"/>
  </stroke>
  <stroke id="737" atlas="0" sx="513" sy="149" w="18" h="16" x="190" y="138" layer="0" colour="#DBCBCA" size="10.52">
    <point x="197.5" y="145.5" pressure="0.91"/>
    <point x="199.87" y="146.65" pressure="0.91"/>
  </stroke>
  <stroke id="738" atlas="0" sx="565" sy="76" w="10" h="18" x="310" y="57" layer="0" colour="#C5C3C5" size="10.52">
    <point x="318.5" y="67.5" pressure="0.91"/>
    <point x="317.48" y="65.08" pressure="0.91"/>
  </stroke>
  <stroke id="739" atlas="0" sx="1304" sy="166" w="18" h="15" x="295" y="197" layer="0" colour="#000000" size="10.52">
    <point x="302.5" y="204.5" pressure="0.91"/>
    <point x="305.13" y="204.5" pressure="0.91"/>
  </stroke>
  <stroke id="740" atlas="0" sx="576" sy="76" w="10" h="18" x="0" y="60" layer="0" colour="#6D6A89" size="10.52">
    <point x="2.5" y="70.5" pressure="0.91"/>
    <point x="2.04" y="67.91" pressure="0.91"/>
  </stroke>
  <stroke id="741" atlas="0" sx="532" sy="149" w="18" h="16" x="27" y="165" layer="0" colour="#DF6059" size="10.52">
    <point x="34.5" y="172.5" pressure="0.91"/>
    <point x="37.03" y="173.21" pressure="0.91"/>
  </stroke>
  <stroke id="742" atlas="0" sx="1037" sy="38" w="16" h="18" x="233" y="186" layer="0" colour="#080808" size="10.52">
    <point x="240.5" y="196.5" pressure="0.91"/>
    <point x="241.27" y="193.99" pressure="0.91"/>
  </stroke>
  <stroke id="743" atlas="0" sx="551" sy="149" w="18" h="16" x="170" y="76" layer="0" colour="#E3D8D4" size="10.52">
    <point x="180.5" y="83.5" pressure="0.91"/>
    <point x="177.95" y="84.16" pressure="0.91"/>
  </stroke>
  <stroke id="744" atlas="0" sx="570" sy="149" w="18" h="16" x="130" y="159" layer="0" colour="#584C50" size="10.52">
    <point x="137.5" y="166.5" pressure="0.91"/>
    <point x="139.92" y="167.52" pressure="0.91"/>
  </stroke>
  <stroke id="745" atlas="0" sx="1054" sy="38" w="16" h="18" x="30" y="33" layer="0" colour="#6F6568" size="10.52">
    <point x="37.5" y="40.5" pressure="0.91"/>
    <point x="38.25" y="43.02" pressure="0.91"/>
  </stroke>
  <stroke id="746" atlas="0" sx="1206" sy="0" w="17" h="18" x="127" y="140" layer="0" colour="#010101" size="10.52">
    <point x="136.5" y="150.5" pressure="0.91"/>
    <point x="135.13" y="148.25" pressure="0.91"/>
  </stroke>
  <stroke id="747" atlas="0" sx="1988" sy="198" w="18" h="9" x="57" y="231" layer="0" colour="#B95623" size="10.52">
    <point x="64.5" y="239.5" pressure="0.91"/>
    <point x="66.97" y="238.6" pressure="0.91"/>
  </stroke>
  <stroke id="748" atlas="0" sx="1836" sy="57" w="15" h="18" x="266" y="82" layer="0" colour="#95877E" size="10.52">
    <point x="273.5" y="89.5" pressure="0.91"/>
    <point x="273.63" y="92.13" pressure="0.91"/>
  </stroke>
  <stroke id="749" atlas="0" sx="589" sy="149" w="18" h="16" x="111" y="37" layer="0" colour="#9C7154" size="10.52">
    <point x="121.5" y="45.5" pressure="0.91"/>
    <point x="119.11" y="44.4" pressure="0.91"/>
  </stroke>
  <stroke id="750" atlas="0" sx="1901" sy="198" w="16" h="10" x="35" y="230" layer="0" colour="#FD524D" size="10.52">
    <point x="43.5" y="237.5" pressure="0.91"/>
    <point x="43.17" y="239.99" pressure="0.91"/>
  </stroke>
  <stroke id="751" atlas="0" sx="1852" sy="57" w="15" h="18" x="59" y="166" layer="0" colour="#BE7C3D" size="10.52">
    <point x="66.5" y="176.5" pressure="0.91"/>
    <point x="66.59" y="173.87" pressure="0.91"/>
  </stroke>
  <stroke id="752" atlas="0" sx="1868" sy="57" w="15" h="18" x="241" y="96" layer="0" colour="#C0BDC1" size="10.52">
    <point x="248.5" y="106.5" pressure="0.91"/>
    <point x="248.46" y="103.87" pressure="0.91"/>
  </stroke>
  <stroke id="753" atlas="0" sx="1071" sy="38" w="16" h="18" x="263" y="32" layer="0" colour="#968B6E" size="10.52">
    <point x="271.5" y="39.5" pressure="0.91"/>
    <point x="270.92" y="42.07" pressure="0.91"/>
  </stroke>
  <stroke id="754" atlas="0" sx="378" sy="113" w="17" h="17" x="146" y="15" layer="0" colour="#927454" size="10.52">
    <point x="153.5" y="24.5" pressure="0.91"/>
    <point x="155.48" y="22.77" pressure="0.91"/>
  </stroke>
  <stroke id="755" atlas="0" sx="1088" sy="38" w="16" h="18" x="28" y="115" layer="0" colour="#59091E" size="10.52">
    <point x="36.5" y="122.5" pressure="0.91"/>
    <point x="35.9" y="125.06" pressure="0.91"/>
  </stroke>
  <stroke id="756" atlas="0" sx="1105" sy="38" w="16" h="18" x="55" y="47" layer="0" colour="#918D83" size="10.52">
    <point x="63.5" y="54.5" pressure="0.91"/>
    <point x="62.49" y="56.93" pressure="0.91"/>
  </stroke>
  <stroke id="757" atlas="0" sx="232" sy="198" w="16" h="11" x="117" y="229" layer="0" colour="#634C8E" size="10.52">
    <point x="124.5" y="239.5" pressure="0.91"/>
    <point x="124.89" y="236.9" pressure="0.91"/>
  </stroke>
  <stroke id="758" atlas="0" sx="1721" sy="198" w="9" h="11" x="311" y="0" layer="0" colour="#8B7E7B" size="10.52">
    <point x="319.5" y="3.5" pressure="0.91"/>
    <point x="319.08" y="0.9" pressure="0.91"/>
  </stroke>
  <stroke id="759" atlas="0" sx="1122" sy="38" w="16" h="18" x="22" y="145" layer="0" colour="#D3BAB9" size="10.52">
    <point x="29.5" y="155.5" pressure="0.91"/>
    <point x="29.87" y="152.9" pressure="0.91"/>
  </stroke>
  <stroke id="760" atlas="0" sx="1139" sy="38" w="16" h="18" x="33" y="38" layer="0" colour="#726B68" size="10.52">
    <point x="40.5" y="45.5" pressure="0.91"/>
    <point x="41.09" y="48.06" pressure="0.91"/>
  </stroke>
  <stroke id="761" atlas="0" sx="608" sy="149" w="18" h="16" x="139" y="178" layer="0" colour="#79625C" size="10.52">
    <point x="149.5" y="186.5" pressure="0.91"/>
    <point x="146.95" y="185.85" pressure="0.91"/>
  </stroke>
  <stroke id="762" atlas="0" sx="1156" sy="38" w="16" h="18" x="226" y="150" layer="0" colour="#807D6F" size="10.52">
    <point x="233.5" y="160.5" pressure="0.91"/>
    <point x="234.46" y="158.05" pressure="0.91"/>
  </stroke>
  <stroke id="763" atlas="0" sx="627" sy="149" w="18" h="16" x="82" y="5" layer="0" colour="#AAA59D" size="10.52">
    <point x="92.5" y="12.5" pressure="0.91"/>
    <point x="89.9" y="12.93" pressure="0.91"/>
  </stroke>
  <stroke id="764" atlas="0" sx="35" sy="183" w="16" h="14" x="298" y="226" layer="0" colour="#0D0D0D" size="10.52">
    <point x="305.5" y="236.5" pressure="0.91"/>
    <point x="305.73" y="233.88" pressure="0.91"/>
  </stroke>
  <stroke id="765" atlas="0" sx="646" sy="149" w="18" h="16" x="78" y="214" layer="0" colour="#C14143" size="10.52">
    <point x="85.5" y="222.5" pressure="0.91"/>
    <point x="87.94" y="221.53" pressure="0.91"/>
  </stroke>
  <stroke id="766" atlas="0" sx="1173" sy="38" w="16" h="18" x="254" y="160" layer="0" colour="#2F2C28" size="10.52">
    <point x="261.5" y="170.5" pressure="0.91"/>
    <point x="261.86" y="167.9" pressure="0.91"/>
  </stroke>
  <stroke id="767" atlas="0" sx="292" sy="183" w="16" h="13" x="89" y="0" layer="0" colour="#B7ADAC" size="10.52">
    <point x="97.5" y="2.5" pressure="0.91"/>
    <point x="96.64" y="4.99" pressure="0.91"/>
  </stroke>
  <stroke id="768" atlas="0" sx="1323" sy="166" w="18" h="15" x="139" y="158" layer="0" colour="#5C595B" size="10.52">
    <point x="146.5" y="165.5" pressure="0.91"/>
    <point x="149.13" y="165.61" pressure="0.91"/>
  </stroke>
  <stroke id="769" atlas="0" sx="383" sy="183" w="18" h="12" x="265" y="0" layer="0" colour="#B2A9A2" size="10.52">
    <point x="275.5" y="3.5" pressure="0.91"/>
    <point x="273.05" y="4.45" pressure="0.91"/>
  </stroke>
  <stroke id="770" atlas="0" sx="1884" sy="57" w="15" h="18" x="67" y="194" layer="0" colour="#D18040" size="10.52">
    <point x="74.5" y="204.5" pressure="0.91"/>
    <point x="74.62" y="201.87" pressure="0.91"/>
  </stroke>
  <stroke id="771" atlas="0" sx="1190" sy="38" w="16" h="18" x="83" y="47" layer="0" colour="#A5A097" size="10.52">
    <point x="91.5" y="57.5" pressure="0.91"/>
    <point x="90.83" y="54.96" pressure="0.91"/>
  </stroke>
  <stroke id="772" atlas="0" sx="665" sy="149" w="18" h="16" x="99" y="86" layer="0" colour="#575157" size="10.52">
    <point x="106.5" y="94.5" pressure="0.91"/>
    <point x="109.11" y="94.17" pressure="0.91"/>
  </stroke>
  <stroke id="773" atlas="0" sx="396" sy="113" w="17" h="17" x="284" y="222" layer="0" colour="#242323" size="10.52">
    <point x="293.5" y="231.5" pressure="0.91"/>
    <point x="291.64" y="229.64" pressure="0.91"/>
  </stroke>
  <stroke id="774" atlas="0" sx="1207" sy="38" w="16" h="18" x="83" y="38" layer="0" colour="#B0A59D" size="10.52">
    <point x="91.5" y="48.5" pressure="0.91"/>
    <point x="91.29" y="45.88" pressure="0.91"/>
  </stroke>
  <stroke id="775" atlas="0" sx="684" sy="149" w="18" h="16" x="139" y="185" layer="0" colour="#9E695B" size="10.52">
    <point x="146.5" y="192.5" pressure="0.91"/>
    <point x="149.03" y="193.23" pressure="0.91"/>
  </stroke>
  <stroke id="776" atlas="0" sx="414" sy="113" w="17" h="17" x="290" y="2" layer="0" colour="#847E77" size="10.52">
    <point x="299.5" y="11.5" pressure="0.91"/>
    <point x="297.7" y="9.59" pressure="0.91"/>
  </stroke>
  <stroke id="777" atlas="0" sx="1900" sy="57" w="15" h="18" x="232" y="86" layer="0" colour="#F9F3F9" size="10.52">
    <point x="239.5" y="93.5" pressure="0.91"/>
    <point x="239.52" y="96.13" pressure="0.91"/>
  </stroke>
  <stroke id="778" atlas="0" sx="432" sy="113" w="17" h="17" x="257" y="110" layer="0" colour="#D6D5D9" size="10.52">
    <point x="266.5" y="119.5" pressure="0.91"/>
    <point x="264.37" y="117.96" pressure="0.91"/>
  </stroke>
  <stroke id="779" atlas="0" sx="450" sy="113" w="17" h="17" x="219" y="114" layer="0" colour="#F1E9E4" size="10.52">
    <point x="228.5" y="121.5" pressure="0.91"/>
    <point x="226.9" y="123.59" pressure="0.91"/>
  </stroke>
  <stroke id="780" atlas="0" sx="703" sy="149" w="18" h="16" x="187" y="28" layer="0" colour="#B3ACA6" size="10.52">
    <point x="197.5" y="36.5" pressure="0.91"/>
    <point x="194.97" y="35.77" pressure="0.91"/>
  </stroke>
  <stroke id="781" atlas="0" sx="297" sy="166" w="16" h="16" x="304" y="177" layer="0" colour="#000000" size="10.52">
    <point x="311.5" y="185.5" pressure="0.91"/>
    <point x="313.95" y="184.55" pressure="0.91"/>
  </stroke>
  <stroke id="782" atlas="0" sx="722" sy="149" w="18" h="16" x="97" y="97" layer="0" colour="#000000" size="10.52">
    <point x="107.5" y="105.5" pressure="0.91"/>
    <point x="105.07" y="104.5" pressure="0.91"/>
  </stroke>
  <stroke id="783" atlas="0" sx="1224" sy="38" w="16" h="18" x="118" y="17" layer="0" colour="#857240" size="10.52">
    <point x="126.5" y="24.5" pressure="0.91"/>
    <point x="126.2" y="27.11" pressure="0.91"/>
  </stroke>
  <stroke id="784" atlas="0" sx="468" sy="113" w="17" h="17" x="7" y="146" layer="0" colour="#7B4847" size="10.52">
    <point x="14.5" y="153.5" pressure="0.91"/>
    <point x="16.16" y="155.54" pressure="0.91"/>
  </stroke>
  <stroke id="785" atlas="0" sx="170" sy="183" w="17" h="13" x="286" y="227" layer="0" colour="#BBB6B4" size="10.52">
    <point x="295.5" y="237.5" pressure="0.91"/>
    <point x="294.09" y="235.28" pressure="0.91"/>
  </stroke>
  <stroke id="786" atlas="0" sx="471" sy="183" w="16" h="12" x="303" y="228" layer="0" colour="#000000" size="10.52">
    <point x="310.5" y="238.5" pressure="0.91"/>
    <point x="311.61" y="236.11" pressure="0.91"/>
  </stroke>
  <stroke id="787" atlas="0" sx="741" sy="149" w="18" h="16" x="148" y="146" layer="0" colour="#10100E" size="10.52">
    <point x="158.5" y="154.5" pressure="0.91"/>
    <point x="155.92" y="154.0" pressure="0.91"/>
  </stroke>
  <stroke id="788" atlas="0" sx="486" sy="113" w="17" h="17" x="131" y="39" layer="0" colour="#826447" size="10.52">
    <point x="140.5" y="46.5" pressure="0.91"/>
    <point x="138.81" y="48.51" pressure="0.91"/>
  </stroke>
  <stroke id="789" atlas="0" sx="52" sy="183" w="16" h="14" x="159" y="0" layer="0" colour="#BBB3B3" size="10.52">
    <point x="167.5" y="6.5" pressure="0.91"/>
    <point x="167.12" y="3.9" pressure="0.91"/>
  </stroke>
  <stroke id="790" atlas="0" sx="1427" sy="76" w="18" h="17" x="197" y="106" layer="0" colour="#ECE6E1" size="10.52">
    <point x="207.5" y="115.5" pressure="0.91"/>
    <point x="205.22" y="114.19" pressure="0.91"/>
  </stroke>
  <stroke id="791" atlas="0" sx="1224" sy="0" w="17" h="18" x="151" y="134" layer="0" colour="#171717" size="10.52">
    <point x="160.5" y="141.5" pressure="0.91"/>
    <point x="159.01" y="143.67" pressure="0.91"/>
  </stroke>
  <stroke id="792" atlas="0" sx="1916" sy="57" w="15" h="18" x="259" y="152" layer="0" colour="#3C3736" size="10.52">
    <point x="266.5" y="159.5" pressure="0.91"/>
    <point x="266.63" y="162.13" pressure="0.91"/>
  </stroke>
  <stroke id="793" atlas="0" sx="760" sy="149" w="18" h="16" x="64" y="95" layer="0" colour="#E4E0E2" size="10.52">
    <point x="74.5" y="102.5" pressure="0.91"/>
    <point x="72.06" y="103.47" pressure="0.91"/>
  </stroke>
  <stroke id="794" atlas="0" sx="779" sy="149" w="18" h="16" x="47" y="30" layer="0" colour="#C5BEAC" size="10.52">
    <point x="57.5" y="38.5" pressure="0.91"/>
    <point x="54.98" y="37.76" pressure="0.91"/>
  </stroke>
  <stroke id="795" atlas="0" sx="1241" sy="38" w="16" h="18" x="217" y="199" layer="0" colour="#9A4342" size="10.52">
    <point x="224.5" y="209.5" pressure="0.91"/>
    <point x="225.59" y="207.11" pressure="0.91"/>
  </stroke>
  <stroke id="796" atlas="0" sx="504" sy="113" w="17" h="17" x="30" y="132" layer="0" colour="#A45F66" size="10.52">
    <point x="39.5" y="141.5" pressure="0.91"/>
    <point x="37.87" y="139.43" pressure="0.91"/>
  </stroke>
  <stroke id="797" atlas="0" sx="1258" sy="38" w="16" h="18" x="114" y="221" layer="0" colour="#9F84D0" size="10.52">
    <point x="122.5" y="231.5" pressure="0.91"/>
    <point x="121.81" y="228.96" pressure="0.91"/>
  </stroke>
  <stroke id="798" atlas="0" sx="179" sy="211" w="16" h="8" x="104" y="232" layer="0" colour="#8C73B6" size="10.52">
    <point x="111.5" y="239.5" pressure="0.91"/>
    <point x="112.3" y="239.99" pressure="0.91"/>
  </stroke>
  <stroke id="799" atlas="0" sx="1275" sy="38" w="16" h="18" x="304" y="10" layer="0" colour="#928E8A" size="10.52">
    <point x="312.5" y="20.5" pressure="0.91"/>
    <point x="311.89" y="17.94" pressure="0.91"/>
  </stroke>
  <stroke id="800" atlas="0" sx="1973" sy="166" w="8" h="15" x="312" y="204" layer="0" colour="#000000" size="10.52">
    <point x="319.5" y="211.5" pressure="0.91"/>
    <point x="319.99" y="211.5" pressure="0.91"/>
  </stroke>
  <stroke id="801" atlas="0" sx="1292" sy="38" w="16" h="18" x="46" y="37" layer="0" colour="#BAAEA4" size="10.52">
    <point x="53.5" y="47.5" pressure="0.91"/>
    <point x="53.96" y="44.91" pressure="0.91"/>
  </stroke>
  <stroke id="802" atlas="0" sx="300" sy="198" w="15" h="11" x="112" y="0" layer="0" colour="#E4DAD8" size="10.52">
    <point x="119.5" y="0.5" pressure="0.91"/>
    <point x="119.4" y="3.13" pressure="0.91"/>
  </stroke>
  <stroke id="803" atlas="0" sx="1309" sy="38" w="16" h="18" x="153" y="22" layer="0" colour="#A2935D" size="10.52">
    <point x="160.5" y="32.5" pressure="0.91"/>
    <point x="161.03" y="29.92" pressure="0.91"/>
  </stroke>
  <stroke id="804" atlas="0" sx="492" sy="76" w="12" h="18" x="0" y="109" layer="0" colour="#B2AAB2" size="10.52">
    <point x="3.5" y="119.5" pressure="0.91"/>
    <point x="3.97" y="116.91" pressure="0.91"/>
  </stroke>
  <stroke id="805" atlas="0" sx="587" sy="76" w="10" h="18" x="0" y="210" layer="0" colour="#F0E1EF" size="10.52">
    <point x="2.5" y="220.5" pressure="0.91"/>
    <point x="2.58" y="217.87" pressure="0.91"/>
  </stroke>
  <stroke id="806" atlas="0" sx="1326" sy="38" w="16" h="18" x="66" y="207" layer="0" colour="#B42225" size="10.52">
    <point x="74.5" y="217.5" pressure="0.91"/>
    <point x="74.32" y="214.88" pressure="0.91"/>
  </stroke>
  <stroke id="807" atlas="0" sx="1342" sy="166" w="18" h="15" x="53" y="77" layer="0" colour="#9F9291" size="10.52">
    <point x="63.5" y="84.5" pressure="0.91"/>
    <point x="60.87" y="84.46" pressure="0.91"/>
  </stroke>
  <stroke id="808" atlas="0" sx="553" sy="76" w="11" h="18" x="0" y="197" layer="0" colour="#E9DBE7" size="10.52">
    <point x="3.5" y="207.5" pressure="0.91"/>
    <point x="3.64" y="204.87" pressure="0.91"/>
  </stroke>
  <stroke id="809" atlas="0" sx="522" sy="113" w="17" h="17" x="212" y="39" layer="0" colour="#E6D6D1" size="10.52">
    <point x="219.5" y="48.5" pressure="0.91"/>
    <point x="221.44" y="46.72" pressure="0.91"/>
  </stroke>
  <stroke id="810" atlas="0" sx="1343" sy="38" w="16" h="18" x="157" y="27" layer="0" colour="#605D27" size="10.52">
    <point x="164.5" y="37.5" pressure="0.91"/>
    <point x="165.28" y="34.99" pressure="0.91"/>
  </stroke>
  <stroke id="811" atlas="0" sx="1932" sy="57" w="15" h="18" x="221" y="186" layer="0" colour="#554E44" size="10.52">
    <point x="228.5" y="196.5" pressure="0.91"/>
    <point x="228.61" y="193.87" pressure="0.91"/>
  </stroke>
  <stroke id="812" atlas="0" sx="1360" sy="38" w="16" h="18" x="296" y="22" layer="0" colour="#B2AEAD" size="10.52">
    <point x="304.5" y="32.5" pressure="0.91"/>
    <point x="304.03" y="29.91" pressure="0.91"/>
  </stroke>
  <stroke id="813" atlas="0" sx="540" sy="113" w="17" h="17" x="270" y="87" layer="0" colour="#85837F" size="10.52">
    <point x="277.5" y="94.5" pressure="0.91"/>
    <point x="279.18" y="96.52" pressure="0.91"/>
  </stroke>
  <stroke id="814" atlas="0" sx="558" sy="113" w="17" h="17" x="181" y="98" layer="0" colour="#B9ADAE" size="10.52">
    <point x="188.5" y="105.5" pressure="0.91"/>
    <point x="190.6" y="107.08" pressure="0.91"/>
  </stroke>
  <stroke id="815" atlas="0" sx="798" sy="149" w="18" h="16" x="119" y="34" layer="0" colour="#7A723A" size="10.52">
    <point x="129.5" y="42.5" pressure="0.91"/>
    <point x="127.05" y="41.55" pressure="0.91"/>
  </stroke>
  <stroke id="816" atlas="0" sx="576" sy="113" w="17" h="17" x="137" y="192" layer="0" colour="#CE8028" size="10.52">
    <point x="146.5" y="201.5" pressure="0.91"/>
    <point x="144.63" y="199.65" pressure="0.91"/>
  </stroke>
  <stroke id="817" atlas="0" sx="1377" sy="38" w="16" h="18" x="301" y="23" layer="0" colour="#7F7C7D" size="10.52">
    <point x="309.5" y="33.5" pressure="0.91"/>
    <point x="308.58" y="31.03" pressure="0.91"/>
  </stroke>
  <stroke id="818" atlas="0" sx="594" sy="113" w="17" h="17" x="290" y="21" layer="0" colour="#959190" size="10.52">
    <point x="297.5" y="30.5" pressure="0.91"/>
    <point x="299.01" y="28.34" pressure="0.91"/>
  </stroke>
  <stroke id="819" atlas="0" sx="612" sy="113" w="17" h="17" x="81" y="131" layer="0" colour="#6A5761" size="10.52">
    <point x="88.5" y="138.5" pressure="0.91"/>
    <point x="90.19" y="140.51" pressure="0.91"/>
  </stroke>
  <stroke id="820" atlas="0" sx="1446" sy="76" w="18" h="17" x="267" y="211" layer="0" colour="#7C7776" size="10.52">
    <point x="277.5" y="220.5" pressure="0.91"/>
    <point x="275.16" y="219.3" pressure="0.91"/>
  </stroke>
  <stroke id="821" atlas="0" sx="817" sy="149" w="18" h="16" x="84" y="84" layer="0" colour="#CAC4C8" size="10.52">
    <point x="91.5" y="92.5" pressure="0.91"/>
    <point x="93.93" y="91.5" pressure="0.91"/>
  </stroke>
  <stroke id="822" atlas="0" sx="1465" sy="76" w="18" h="17" x="190" y="48" layer="0" colour="#E5DCD2" size="10.52">
    <point x="197.5" y="57.5" pressure="0.91"/>
    <point x="199.74" y="56.12" pressure="0.91"/>
  </stroke>
  <stroke id="823" atlas="0" sx="1394" sy="38" w="16" h="18" x="290" y="87" layer="0" colour="#B3AEA8" size="10.52">
    <point x="298.5" y="97.5" pressure="0.91"/>
    <point x="297.68" y="95.0" pressure="0.91"/>
  </stroke>
  <stroke id="824" atlas="0" sx="439" sy="76" w="13" h="18" x="307" y="69" layer="0" colour="#B6B1B1" size="10.52">
    <point x="315.5" y="79.5" pressure="0.91"/>
    <point x="314.38" y="77.12" pressure="0.91"/>
  </stroke>
  <stroke id="825" atlas="0" sx="630" sy="113" w="17" h="17" x="46" y="22" layer="0" colour="#B9B0A2" size="10.52">
    <point x="53.5" y="31.5" pressure="0.91"/>
    <point x="55.32" y="29.6" pressure="0.91"/>
  </stroke>
  <stroke id="826" atlas="0" sx="1411" sy="38" w="16" h="18" x="66" y="217" layer="0" colour="#CE6F2C" size="10.52">
    <point x="74.5" y="227.5" pressure="0.91"/>
    <point x="73.75" y="224.98" pressure="0.91"/>
  </stroke>
  <stroke id="827" atlas="0" sx="316" sy="198" w="15" h="11" x="145" y="229" layer="0" colour="#C89B95" size="10.52">
    <point x="152.5" y="236.5" pressure="0.91"/>
    <point x="152.38" y="239.13" pressure="0.91"/>
  </stroke>
  <stroke id="828" atlas="0" sx="836" sy="149" w="18" h="16" x="123" y="160" layer="0" colour="#2D1616" size="10.52">
    <point x="130.5" y="167.5" pressure="0.91"/>
    <point x="133.05" y="168.14" pressure="0.91"/>
  </stroke>
  <stroke id="829" atlas="0" sx="855" sy="149" w="18" h="16" x="117" y="209" layer="0" colour="#EE564B" size="10.52">
    <point x="124.5" y="217.5" pressure="0.91"/>
    <point x="127.12" y="217.24" pressure="0.91"/>
  </stroke>
  <stroke id="830" atlas="0" sx="1484" sy="76" w="18" h="17" x="273" y="214" layer="0" colour="#383635" size="10.52">
    <point x="283.5" y="223.5" pressure="0.91"/>
    <point x="281.31" y="222.04" pressure="0.91"/>
  </stroke>
  <stroke id="831" atlas="0" sx="874" sy="149" w="18" h="16" x="143" y="35" layer="0" colour="#A19E63" size="10.52">
    <point x="150.5" y="42.5" pressure="0.91"/>
    <point x="153.12" y="42.69" pressure="0.91"/>
  </stroke>
  <stroke id="832" atlas="0" sx="1242" sy="0" w="17" h="18" x="5" y="30" layer="0" colour="#040309" size="10.52">
    <point x="14.5" y="37.5" pressure="0.91"/>
    <point x="13.12" y="39.74" pressure="0.91"/>
  </stroke>
  <stroke id="833" atlas="0" sx="1503" sy="76" w="18" h="17" x="17" y="223" layer="0" colour="#DF907B" size="10.52">
    <point x="24.5" y="232.5" pressure="0.91"/>
    <point x="26.83" y="231.27" pressure="0.91"/>
  </stroke>
  <stroke id="834" atlas="0" sx="1948" sy="57" w="15" h="18" x="111" y="93" layer="0" colour="#81655A" size="10.52">
    <point x="118.5" y="100.5" pressure="0.91"/>
    <point x="118.5" y="103.13" pressure="0.91"/>
  </stroke>
  <stroke id="835" atlas="0" sx="893" sy="149" w="18" h="16" x="91" y="92" layer="0" colour="#0A090A" size="10.52">
    <point x="98.5" y="100.5" pressure="0.91"/>
    <point x="100.95" y="99.56" pressure="0.91"/>
  </stroke>
  <stroke id="836" atlas="0" sx="1964" sy="57" w="15" h="18" x="224" y="135" layer="0" colour="#CCC7C9" size="10.52">
    <point x="231.5" y="145.5" pressure="0.91"/>
    <point x="231.49" y="142.87" pressure="0.91"/>
  </stroke>
  <stroke id="837" atlas="0" sx="648" sy="113" w="17" h="17" x="108" y="77" layer="0" colour="#BD9188" size="10.52">
    <point x="117.5" y="84.5" pressure="0.91"/>
    <point x="115.47" y="86.17" pressure="0.91"/>
  </stroke>
  <stroke id="838" atlas="0" sx="1428" sy="38" w="16" h="18" x="242" y="63" layer="0" colour="#9D9A9A" size="10.52">
    <point x="250.5" y="73.5" pressure="0.91"/>
    <point x="250.15" y="70.89" pressure="0.91"/>
  </stroke>
  <stroke id="839" atlas="0" sx="1445" sy="38" w="16" h="18" x="297" y="80" layer="0" colour="#A49E9D" size="10.52">
    <point x="305.5" y="90.5" pressure="0.91"/>
    <point x="304.65" y="88.01" pressure="0.91"/>
  </stroke>
  <stroke id="840" atlas="0" sx="1980" sy="57" w="15" h="18" x="305" y="60" layer="0" colour="#CAC8C9" size="10.52">
    <point x="313.5" y="70.5" pressure="0.91"/>
    <point x="313.22" y="67.89" pressure="0.91"/>
  </stroke>
  <stroke id="841" atlas="0" sx="666" sy="113" w="17" h="17" x="57" y="185" layer="0" colour="#FC7162" size="10.52">
    <point x="64.5" y="194.5" pressure="0.91"/>
    <point x="66.16" y="192.46" pressure="0.91"/>
  </stroke>
  <stroke id="842" atlas="0" sx="684" sy="113" w="17" h="17" x="61" y="105" layer="0" colour="#F0EDF3" size="10.52">
    <point x="68.5" y="114.5" pressure="0.91"/>
    <point x="70.64" y="112.97" pressure="0.91"/>
  </stroke>
  <stroke id="843" atlas="0" sx="1918" sy="198" w="16" h="10" x="123" y="230" layer="0" colour="#834337" size="10.52">
    <point x="130.5" y="237.5" pressure="0.91"/>
    <point x="131.36" y="239.99" pressure="0.91"/>
  </stroke>
  <stroke id="844" atlas="0" sx="439" sy="166" w="11" h="16" x="309" y="32" layer="0" colour="#BBB8BC" size="10.52">
    <point x="319.5" y="40.5" pressure="0.91"/>
    <point x="316.9" y="40.13" pressure="0.91"/>
  </stroke>
  <stroke id="845" atlas="0" sx="702" sy="113" w="17" h="17" x="139" y="39" layer="0" colour="#756C36" size="10.52">
    <point x="148.5" y="48.5" pressure="0.91"/>
    <point x="146.89" y="46.42" pressure="0.91"/>
  </stroke>
  <stroke id="846" atlas="0" sx="1462" sy="38" w="16" h="18" x="242" y="6" layer="0" colour="#9F8D4A" size="10.52">
    <point x="250.5" y="16.5" pressure="0.91"/>
    <point x="250.27" y="13.88" pressure="0.91"/>
  </stroke>
  <stroke id="847" atlas="0" sx="1260" sy="0" w="17" h="18" x="80" y="62" layer="0" colour="#BFB5B3" size="10.52">
    <point x="89.5" y="69.5" pressure="0.91"/>
    <point x="88.02" y="71.67" pressure="0.91"/>
  </stroke>
  <stroke id="848" atlas="0" sx="912" sy="149" w="18" h="16" x="150" y="152" layer="0" colour="#3A3936" size="10.52">
    <point x="160.5" y="160.5" pressure="0.91"/>
    <point x="157.9" y="160.11" pressure="0.91"/>
  </stroke>
  <stroke id="849" atlas="0" sx="1522" sy="76" w="18" h="17" x="42" y="133" layer="0" colour="#A23021" size="10.52">
    <point x="52.5" y="140.5" pressure="0.91"/>
    <point x="50.26" y="141.88" pressure="0.91"/>
  </stroke>
  <stroke id="850" atlas="0" sx="931" sy="149" w="18" h="16" x="32" y="171" layer="0" colour="#D17C3E" size="10.52">
    <point x="39.5" y="178.5" pressure="0.91"/>
    <point x="42.12" y="178.72" pressure="0.91"/>
  </stroke>
  <stroke id="851" atlas="0" sx="1541" sy="76" w="18" h="17" x="6" y="81" layer="0" colour="#5A0924" size="10.52">
    <point x="16.5" y="88.5" pressure="0.91"/>
    <point x="14.21" y="89.8" pressure="0.91"/>
  </stroke>
  <stroke id="852" atlas="0" sx="1278" sy="0" w="17" h="18" x="283" y="27" layer="0" colour="#949193" size="10.52">
    <point x="292.5" y="37.5" pressure="0.91"/>
    <point x="291.19" y="35.22" pressure="0.91"/>
  </stroke>
  <stroke id="853" atlas="0" sx="720" sy="113" w="17" h="17" x="61" y="182" layer="0" colour="#EB5C4C" size="10.52">
    <point x="70.5" y="191.5" pressure="0.91"/>
    <point x="69.0" y="189.34" pressure="0.91"/>
  </stroke>
  <stroke id="854" atlas="0" sx="1361" sy="166" w="18" h="15" x="239" y="185" layer="0" colour="#171717" size="10.52">
    <point x="246.5" y="192.5" pressure="0.91"/>
    <point x="249.13" y="192.49" pressure="0.91"/>
  </stroke>
  <stroke id="855" atlas="0" sx="950" sy="149" w="18" h="16" x="14" y="210" layer="0" colour="#CD8B70" size="10.52">
    <point x="24.5" y="217.5" pressure="0.91"/>
    <point x="21.88" y="217.73" pressure="0.91"/>
  </stroke>
  <stroke id="856" atlas="0" sx="1479" sy="38" w="16" h="18" x="301" y="93" layer="0" colour="#A4A197" size="10.52">
    <point x="308.5" y="103.5" pressure="0.91"/>
    <point x="308.75" y="100.88" pressure="0.91"/>
  </stroke>
  <stroke id="857" atlas="0" sx="1496" sy="38" w="16" h="18" x="11" y="196" layer="0" colour="#A9374D" size="10.52">
    <point x="19.5" y="203.5" pressure="0.91"/>
    <point x="18.61" y="205.98" pressure="0.91"/>
  </stroke>
  <stroke id="858" atlas="0" sx="1513" sy="38" w="16" h="18" x="181" y="25" layer="0" colour="#C8BFBE" size="10.52">
    <point x="189.5" y="32.5" pressure="0.91"/>
    <point x="189.08" y="35.1" pressure="0.91"/>
  </stroke>
  <stroke id="859" atlas="0" sx="1296" sy="0" w="17" h="18" x="99" y="101" layer="0" colour="#000000" size="10.52">
    <point x="106.5" y="111.5" pressure="0.91"/>
    <point x="107.97" y="109.32" pressure="0.91"/>
  </stroke>
  <stroke id="860" atlas="0" sx="738" sy="113" w="17" h="17" x="284" y="37" layer="0" colour="#B2B0B2" size="10.52">
    <point x="293.5" y="46.5" pressure="0.91"/>
    <point x="291.64" y="44.64" pressure="0.91"/>
  </stroke>
  <stroke id="861" atlas="0" sx="1952" sy="166" w="10" h="15" x="310" y="175" layer="0" colour="#000000" size="10.52">
    <point x="317.5" y="182.5" pressure="0.91"/>
    <point x="319.99" y="182.5" pressure="0.91"/>
  </stroke>
  <stroke id="862" atlas="0" sx="1314" sy="0" w="17" h="18" x="231" y="52" layer="0" colour="#CDC8C8" size="10.52">
    <point x="238.5" y="59.5" pressure="0.91"/>
    <point x="239.96" y="61.69" pressure="0.91"/>
  </stroke>
  <stroke id="863" atlas="0" sx="1560" sy="76" w="18" h="17" x="130" y="170" layer="0" colour="#502323" size="10.52">
    <point x="140.5" y="177.5" pressure="0.91"/>
    <point x="138.2" y="178.78" pressure="0.91"/>
  </stroke>
  <stroke id="864" atlas="0" sx="756" sy="113" w="17" h="17" x="273" y="103" layer="0" colour="#77756F" size="10.52">
    <point x="280.5" y="110.5" pressure="0.91"/>
    <point x="282.55" y="112.14" pressure="0.91"/>
  </stroke>
  <stroke id="865" atlas="0" sx="774" sy="113" w="17" h="17" x="11" y="0" layer="0" colour="#878281" size="10.52">
    <point x="20.5" y="7.5" pressure="0.91"/>
    <point x="19.0" y="9.66" pressure="0.91"/>
  </stroke>
  <stroke id="866" atlas="0" sx="1380" sy="166" w="18" h="15" x="290" y="206" layer="0" colour="#000000" size="10.52">
    <point x="297.5" y="213.5" pressure="0.91"/>
    <point x="300.13" y="213.5" pressure="0.91"/>
  </stroke>
  <stroke id="867" atlas="0" sx="792" sy="113" w="17" h="17" x="69" y="172" layer="0" colour="#EC7645" size="10.52">
    <point x="76.5" y="179.5" pressure="0.91"/>
    <point x="78.5" y="181.21" pressure="0.91"/>
  </stroke>
  <stroke id="868" atlas="0" sx="810" sy="113" w="17" h="17" x="170" y="29" layer="0" colour="#634025" size="10.52">
    <point x="177.5" y="38.5" pressure="0.91"/>
    <point x="179.64" y="36.97" pressure="0.91"/>
  </stroke>
  <stroke id="869" atlas="0" sx="969" sy="149" w="18" h="16" x="66" y="55" layer="0" colour="#A19995" size="10.52">
    <point x="73.5" y="62.5" pressure="0.91"/>
    <point x="75.89" y="63.6" pressure="0.91"/>
  </stroke>
  <stroke id="870" atlas="0" sx="1530" sy="38" w="16" h="18" x="277" y="24" layer="0" colour="#C6C1BF" size="10.52">
    <point x="285.5" y="31.5" pressure="0.91"/>
    <point x="285.22" y="34.11" pressure="0.91"/>
  </stroke>
  <stroke id="871" atlas="0" sx="828" sy="113" w="17" h="17" x="271" y="95" layer="0" colour="#B7B4AE" size="10.52">
    <point x="278.5" y="104.5" pressure="0.91"/>
    <point x="280.29" y="102.57" pressure="0.91"/>
  </stroke>
  <stroke id="872" atlas="0" sx="1547" sy="38" w="16" h="18" x="221" y="177" layer="0" colour="#918579" size="10.52">
    <point x="228.5" y="187.5" pressure="0.91"/>
    <point x="229.23" y="184.97" pressure="0.91"/>
  </stroke>
  <stroke id="873" atlas="0" sx="988" sy="149" w="18" h="16" x="252" y="95" layer="0" colour="#000000" size="10.52">
    <point x="262.5" y="102.5" pressure="0.91"/>
    <point x="259.97" y="103.2" pressure="0.91"/>
  </stroke>
  <stroke id="874" atlas="0" sx="1579" sy="76" w="18" h="17" x="123" y="59" layer="0" colour="#C69E8D" size="10.52">
    <point x="133.5" y="66.5" pressure="0.91"/>
    <point x="131.27" y="67.9" pressure="0.91"/>
  </stroke>
  <stroke id="875" atlas="0" sx="846" sy="113" w="17" h="17" x="4" y="87" layer="0" colour="#A03E57" size="10.52">
    <point x="13.5" y="96.5" pressure="0.91"/>
    <point x="11.97" y="94.36" pressure="0.91"/>
  </stroke>
  <stroke id="876" atlas="0" sx="1564" sy="38" w="16" h="18" x="137" y="46" layer="0" colour="#D9C2A9" size="10.52">
    <point x="145.5" y="56.5" pressure="0.91"/>
    <point x="145.2" y="53.89" pressure="0.91"/>
  </stroke>
  <stroke id="877" atlas="0" sx="1928" sy="166" w="11" h="15" x="309" y="190" layer="0" colour="#000000" size="10.52">
    <point x="316.5" y="197.5" pressure="0.91"/>
    <point x="319.13" y="197.5" pressure="0.91"/>
  </stroke>
  <stroke id="878" atlas="0" sx="1598" sy="76" w="18" h="17" x="119" y="68" layer="0" colour="#FFE3BF" size="10.52">
    <point x="126.5" y="77.5" pressure="0.91"/>
    <point x="128.73" y="76.11" pressure="0.91"/>
  </stroke>
  <stroke id="879" atlas="0" sx="1007" sy="149" w="18" h="16" x="131" y="180" layer="0" colour="#A55536" size="10.52">
    <point x="141.5" y="187.5" pressure="0.91"/>
    <point x="138.89" y="187.8" pressure="0.91"/>
  </stroke>
  <stroke id="880" atlas="0" sx="1581" sy="38" w="16" h="18" x="258" y="179" layer="0" colour="#000000" size="10.52">
    <point x="265.5" y="189.5" pressure="0.91"/>
    <point x="265.88" y="186.9" pressure="0.91"/>
  </stroke>
  <stroke id="881" atlas="0" sx="1598" sy="38" w="16" h="18" x="54" y="211" layer="0" colour="#F09841" size="10.52">
    <point x="61.5" y="221.5" pressure="0.91"/>
    <point x="62.37" y="219.02" pressure="0.91"/>
  </stroke>
  <stroke id="882" atlas="0" sx="864" sy="113" w="17" h="17" x="94" y="27" layer="0" colour="#7B6F52" size="10.52">
    <point x="101.5" y="36.5" pressure="0.91"/>
    <point x="103.03" y="34.36" pressure="0.91"/>
  </stroke>
  <stroke id="883" atlas="0" sx="882" sy="113" w="17" h="17" x="94" y="17" layer="0" colour="#D9D6C9" size="10.52">
    <point x="101.5" y="26.5" pressure="0.91"/>
    <point x="103.64" y="24.97" pressure="0.91"/>
  </stroke>
  <stroke id="884" atlas="0" sx="900" sy="113" w="17" h="17" x="164" y="1" layer="0" colour="#DAD1D0" size="10.52">
    <point x="171.5" y="10.5" pressure="0.91"/>
    <point x="173.0" y="8.34" pressure="0.91"/>
  </stroke>
  <stroke id="885" atlas="0" sx="1617" sy="76" w="18" h="17" x="90" y="147" layer="0" colour="#584233" size="10.52">
    <point x="97.5" y="154.5" pressure="0.91"/>
    <point x="99.76" y="155.84" pressure="0.91"/>
  </stroke>
  <stroke id="886" atlas="0" sx="1026" sy="149" w="18" h="16" x="139" y="68" layer="0" colour="#D6B48C" size="10.52">
    <point x="146.5" y="75.5" pressure="0.91"/>
    <point x="149.04" y="76.17" pressure="0.91"/>
  </stroke>
  <stroke id="887" atlas="0" sx="918" sy="113" w="17" h="17" x="163" y="108" layer="0" colour="#A69CA1" size="10.52">
    <point x="170.5" y="115.5" pressure="0.91"/>
    <point x="172.54" y="117.16" pressure="0.91"/>
  </stroke>
  <stroke id="888" atlas="0" sx="936" sy="113" w="17" h="17" x="293" y="52" layer="0" colour="#A7A4A4" size="10.52">
    <point x="302.5" y="61.5" pressure="0.91"/>
    <point x="300.56" y="59.72" pressure="0.91"/>
  </stroke>
  <stroke id="889" atlas="0" sx="1615" sy="38" w="16" h="18" x="193" y="166" layer="0" colour="#D86743" size="10.52">
    <point x="200.5" y="173.5" pressure="0.91"/>
    <point x="201.13" y="176.05" pressure="0.91"/>
  </stroke>
  <stroke id="890" atlas="0" sx="1332" sy="0" w="17" h="18" x="171" y="125" layer="0" colour="#362F30" size="10.52">
    <point x="178.5" y="132.5" pressure="0.91"/>
    <point x="179.72" y="134.83" pressure="0.91"/>
  </stroke>
  <stroke id="891" atlas="0" sx="1636" sy="76" w="18" h="17" x="60" y="203" layer="0" colour="#F6543F" size="10.52">
    <point x="67.5" y="210.5" pressure="0.91"/>
    <point x="69.67" y="211.99" pressure="0.91"/>
  </stroke>
  <stroke id="892" atlas="0" sx="1996" sy="57" w="15" h="18" x="261" y="75" layer="0" colour="#553116" size="10.52">
    <point x="268.5" y="82.5" pressure="0.91"/>
    <point x="268.65" y="85.13" pressure="0.91"/>
  </stroke>
  <stroke id="893" atlas="0" sx="1045" sy="149" w="18" h="16" x="261" y="200" layer="0" colour="#0B0B0B" size="10.52">
    <point x="271.5" y="208.5" pressure="0.91"/>
    <point x="268.94" y="207.89" pressure="0.91"/>
  </stroke>
  <stroke id="894" atlas="0" sx="1064" sy="149" w="18" h="16" x="105" y="214" layer="0" colour="#925C7F" size="10.52">
    <point x="115.5" y="222.5" pressure="0.91"/>
    <point x="112.88" y="222.25" pressure="0.91"/>
  </stroke>
  <stroke id="895" atlas="0" sx="1655" sy="76" w="18" h="17" x="19" y="201" layer="0" colour="#C34C3C" size="10.52">
    <point x="29.5" y="208.5" pressure="0.91"/>
    <point x="27.27" y="209.9" pressure="0.91"/>
  </stroke>
  <stroke id="896" atlas="0" sx="1632" sy="38" w="16" h="18" x="256" y="81" layer="0" colour="#120A01" size="10.52">
    <point x="263.5" y="88.5" pressure="0.91"/>
    <point x="264.3" y="91.0" pressure="0.91"/>
  </stroke>
  <stroke id="897" atlas="0" sx="1350" sy="0" w="17" h="18" x="219" y="120" layer="0" colour="#F2EEF1" size="10.52">
    <point x="228.5" y="127.5" pressure="0.91"/>
    <point x="227.1" y="129.72" pressure="0.91"/>
  </stroke>
  <stroke id="898" atlas="0" sx="2012" sy="57" w="15" h="18" x="178" y="104" layer="0" colour="#F1E9E2" size="10.52">
    <point x="185.5" y="111.5" pressure="0.91"/>
    <point x="185.39" y="114.13" pressure="0.91"/>
  </stroke>
  <stroke id="899" atlas="0" sx="497" sy="166" w="9" h="16" x="311" y="138" layer="0" colour="#ABA39C" size="10.52">
    <point x="318.5" y="146.5" pressure="0.91"/>
    <point x="319.99" y="145.39" pressure="0.91"/>
  </stroke>
  <stroke id="900" atlas="0" sx="1649" sy="38" w="16" h="18" x="32" y="100" layer="0" colour="#8F2310" size="10.52">
    <point x="40.5" y="107.5" pressure="0.91"/>
    <point x="40.04" y="110.09" pressure="0.91"/>
  </stroke>
  <stroke id="901" atlas="0" sx="1666" sy="38" w="16" h="18" x="150" y="210" layer="0" colour="#E0CABA" size="10.52">
    <point x="158.5" y="217.5" pressure="0.91"/>
    <point x="157.45" y="219.91" pressure="0.91"/>
  </stroke>
  <stroke id="902" atlas="0" sx="1399" sy="166" w="18" h="15" x="188" y="110" layer="0" colour="#BCB7B3" size="10.52">
    <point x="198.5" y="117.5" pressure="0.91"/>
    <point x="195.87" y="117.52" pressure="0.91"/>
  </stroke>
  <stroke id="903" atlas="0" sx="249" sy="198" w="16" h="11" x="195" y="0" layer="0" colour="#B5AEAB" size="10.52">
    <point x="203.5" y="0.5" pressure="0.91"/>
    <point x="202.56" y="2.96" pressure="0.91"/>
  </stroke>
  <stroke id="904" atlas="0" sx="1683" sy="38" w="16" h="18" x="225" y="212" layer="0" colour="#736C68" size="10.52">
    <point x="233.5" y="219.5" pressure="0.91"/>
    <point x="232.42" y="221.9" pressure="0.91"/>
  </stroke>
  <stroke id="905" atlas="0" sx="2028" sy="57" w="15" h="18" x="6" y="117" layer="0" colour="#CAB6B4" size="10.52">
    <point x="13.5" y="127.5" pressure="0.91"/>
    <point x="13.6" y="124.87" pressure="0.91"/>
  </stroke>
  <stroke id="906" atlas="0" sx="1083" sy="149" w="18" h="16" x="189" y="37" layer="0" colour="#C1BBB5" size="10.52">
    <point x="196.5" y="45.5" pressure="0.91"/>
    <point x="198.98" y="44.62" pressure="0.91"/>
  </stroke>
  <stroke id="907" atlas="0" sx="1102" sy="149" w="18" h="16" x="297" y="104" layer="0" colour="#9D9590" size="10.52">
    <point x="304.5" y="112.5" pressure="0.91"/>
    <point x="307.11" y="112.18" pressure="0.91"/>
  </stroke>
  <stroke id="908" atlas="0" sx="2026" sy="198" w="17" h="9" x="281" y="0" layer="0" colour="#A89793" size="10.52">
    <point x="290.5" y="1.5" pressure="0.91"/>
    <point x="288.94" y="0.0" pressure="0.91"/>
  </stroke>
  <stroke id="909" atlas="0" sx="1700" sy="38" w="16" h="18" x="293" y="134" layer="0" colour="#D0C1BD" size="10.52">
    <point x="300.5" y="144.5" pressure="0.91"/>
    <point x="301.19" y="141.96" pressure="0.91"/>
  </stroke>
  <stroke id="910" atlas="0" sx="1717" sy="38" w="16" h="18" x="210" y="32" layer="0" colour="#E1CFCC" size="10.52">
    <point x="218.5" y="42.5" pressure="0.91"/>
    <point x="218.19" y="39.89" pressure="0.91"/>
  </stroke>
  <stroke id="911" atlas="0" sx="1734" sy="38" w="16" h="18" x="193" y="186" layer="0" colour="#DE643D" size="10.52">
    <point x="200.5" y="193.5" pressure="0.91"/>
    <point x="201.21" y="196.03" pressure="0.91"/>
  </stroke>
  <stroke id="912" atlas="0" sx="1751" sy="38" w="16" h="18" x="297" y="123" layer="0" colour="#ADA99B" size="10.52">
    <point x="304.5" y="133.5" pressure="0.91"/>
    <point x="304.83" y="130.89" pressure="0.91"/>
  </stroke>
  <stroke id="913" atlas="0" sx="330" sy="166" w="15" h="16" x="305" y="111" layer="0" colour="#A6A397" size="10.52">
    <point x="312.5" y="119.5" pressure="0.91"/>
    <point x="315.04" y="118.81" pressure="0.91"/>
  </stroke>
  <stroke id="914" atlas="0" sx="1768" sy="38" w="16" h="18" x="196" y="31" layer="0" colour="#CEC2BE" size="10.52">
    <point x="203.5" y="41.5" pressure="0.91"/>
    <point x="204.4" y="39.03" pressure="0.91"/>
  </stroke>
  <stroke id="915" atlas="0" sx="954" sy="113" w="17" h="17" x="264" y="148" layer="0" colour="#B4A7A5" size="10.52">
    <point x="271.5" y="157.5" pressure="0.91"/>
    <point x="273.31" y="155.6" pressure="0.91"/>
  </stroke>
  <stroke id="916" atlas="0" sx="972" sy="113" w="17" h="17" x="204" y="48" layer="0" colour="#BBADA9" size="10.52">
    <point x="211.5" y="57.5" pressure="0.91"/>
    <point x="213.5" y="55.79" pressure="0.91"/>
  </stroke>
  <stroke id="917" atlas="0" sx="188" sy="183" w="17" h="13" x="197" y="227" layer="0" colour="#231209" size="10.52">
    <point x="204.5" y="237.5" pressure="0.91"/>
    <point x="205.83" y="235.23" pressure="0.91"/>
  </stroke>
  <stroke id="918" atlas="0" sx="145" sy="198" w="17" h="11" x="151" y="229" layer="0" colour="#C09171" size="10.52">
    <point x="158.5" y="239.5" pressure="0.91"/>
    <point x="159.76" y="237.19" pressure="0.91"/>
  </stroke>
  <stroke id="919" atlas="0" sx="1940" sy="166" w="11" h="15" x="309" y="167" layer="0" colour="#0C0C0A" size="10.52">
    <point x="316.5" y="174.5" pressure="0.91"/>
    <point x="319.13" y="174.52" pressure="0.91"/>
  </stroke>
  <stroke id="920" atlas="0" sx="1418" sy="166" w="18" h="15" x="226" y="0" layer="0" colour="#CBC4BC" size="10.52">
    <point x="236.5" y="7.5" pressure="0.91"/>
    <point x="233.98" y="6.74" pressure="0.91"/>
  </stroke>
  <stroke id="921" atlas="0" sx="1995" sy="113" w="15" h="17" x="0" y="223" layer="0" colour="#B7A9AD" size="10.52">
    <point x="6.5" y="233.5" pressure="0.91"/>
    <point x="6.78" y="230.88" pressure="0.91"/>
  </stroke>
  <stroke id="922" atlas="0" sx="1437" sy="166" w="18" h="15" x="13" y="30" layer="0" colour="#8A8281" size="10.52">
    <point x="23.5" y="37.5" pressure="0.91"/>
    <point x="20.87" y="37.45" pressure="0.91"/>
  </stroke>
  <stroke id="923" atlas="0" sx="990" sy="113" w="17" h="17" x="85" y="119" layer="0" colour="#928F8C" size="10.52">
    <point x="94.5" y="128.5" pressure="0.91"/>
    <point x="92.58" y="126.71" pressure="0.91"/>
  </stroke>
  <stroke id="924" atlas="0" sx="1008" sy="113" w="17" h="17" x="67" y="87" layer="0" colour="#E8E1DB" size="10.52">
    <point x="76.5" y="94.5" pressure="0.91"/>
    <point x="74.52" y="96.23" pressure="0.91"/>
  </stroke>
  <stroke id="925" atlas="0" sx="1368" sy="0" w="17" h="18" x="81" y="170" layer="0" colour="#FFAB50" size="10.52">
    <point x="88.5" y="180.5" pressure="0.91"/>
    <point x="89.71" y="178.16" pressure="0.91"/>
  </stroke>
  <stroke id="926" atlas="0" sx="266" sy="198" w="16" h="11" x="30" y="229" layer="0" colour="#F5AB54" size="10.52">
    <point x="37.5" y="239.5" pressure="0.91"/>
    <point x="37.79" y="236.89" pressure="0.91"/>
  </stroke>
  <stroke id="927" atlas="0" sx="1674" sy="76" w="18" h="17" x="218" y="61" layer="0" colour="#C8BEB5" size="10.52">
    <point x="225.5" y="68.5" pressure="0.91"/>
    <point x="227.67" y="69.99" pressure="0.91"/>
  </stroke>
  <stroke id="928" atlas="0" sx="1386" sy="0" w="17" h="18" x="15" y="149" layer="0" colour="#93867E" size="10.52">
    <point x="22.5" y="156.5" pressure="0.91"/>
    <point x="23.83" y="158.77" pressure="0.91"/>
  </stroke>
  <stroke id="929" atlas="0" sx="1026" sy="113" w="17" h="17" x="214" y="130" layer="0" colour="#CCCACE" size="10.52">
    <point x="223.5" y="139.5" pressure="0.91"/>
    <point x="221.92" y="137.4" pressure="0.91"/>
  </stroke>
  <stroke id="930" atlas="0" sx="1456" sy="166" w="18" h="15" x="25" y="176" layer="0" colour="#F59042" size="10.52">
    <point x="35.5" y="183.5" pressure="0.91"/>
    <point x="32.87" y="183.35" pressure="0.91"/>
  </stroke>
  <stroke id="931" atlas="0" sx="1121" sy="149" w="18" h="16" x="48" y="182" layer="0" colour="#DE8B52" size="10.52">
    <point x="58.5" y="189.5" pressure="0.91"/>
    <point x="56.05" y="190.46" pressure="0.91"/>
  </stroke>
  <stroke id="932" atlas="0" sx="1404" sy="0" w="17" h="18" x="166" y="210" layer="0" colour="#A96E74" size="10.52">
    <point x="175.5" y="220.5" pressure="0.91"/>
    <point x="174.09" y="218.28" pressure="0.91"/>
  </stroke>
  <stroke id="933" atlas="0" sx="1785" sy="38" w="16" h="18" x="101" y="127" layer="0" colour="#252120" size="10.52">
    <point x="109.5" y="137.5" pressure="0.91"/>
    <point x="108.76" y="134.98" pressure="0.91"/>
  </stroke>
  <stroke id="934" atlas="0" sx="1044" sy="113" w="17" h="17" x="293" y="99" layer="0" colour="#C5C0B4" size="10.52">
    <point x="300.5" y="108.5" pressure="0.91"/>
    <point x="302.47" y="106.75" pressure="0.91"/>
  </stroke>
  <stroke id="935" atlas="0" sx="1140" sy="149" w="18" h="16" x="213" y="106" layer="0" colour="#D2CAC3" size="10.52">
    <point x="220.5" y="114.5" pressure="0.91"/>
    <point x="223.09" y="114.06" pressure="0.91"/>
  </stroke>
  <stroke id="936" atlas="0" sx="1802" sy="38" w="16" h="18" x="231" y="96" layer="0" colour="#F3EDF1" size="10.52">
    <point x="238.5" y="103.5" pressure="0.91"/>
    <point x="238.71" y="106.12" pressure="0.91"/>
  </stroke>
  <stroke id="937" atlas="0" sx="1159" sy="149" w="18" h="16" x="144" y="110" layer="0" colour="#252218" size="10.52">
    <point x="151.5" y="118.5" pressure="0.91"/>
    <point x="154.01" y="117.73" pressure="0.91"/>
  </stroke>
  <stroke id="938" atlas="0" sx="1789" sy="198" w="18" h="10" x="149" y="0" layer="0" colour="#F0E7EB" size="10.52">
    <point x="159.5" y="2.5" pressure="0.91"/>
    <point x="157.27" y="1.1" pressure="0.91"/>
  </stroke>
  <stroke id="939" atlas="0" sx="1808" sy="198" w="18" h="10" x="184" y="0" layer="0" colour="#E4D8D8" size="10.52">
    <point x="191.5" y="2.5" pressure="0.91"/>
    <point x="193.75" y="1.14" pressure="0.91"/>
  </stroke>
  <stroke id="940" atlas="0" sx="1178" sy="149" w="18" h="16" x="30" y="159" layer="0" colour="#E59856" size="10.52">
    <point x="40.5" y="166.5" pressure="0.91"/>
    <point x="37.9" y="166.92" pressure="0.91"/>
  </stroke>
  <stroke id="941" atlas="0" sx="1819" sy="38" w="16" h="18" x="65" y="65" layer="0" colour="#B2A7A5" size="10.52">
    <point x="73.5" y="72.5" pressure="0.91"/>
    <point x="73.1" y="75.1" pressure="0.91"/>
  </stroke>
  <stroke id="942" atlas="0" sx="516" sy="166" w="8" h="16" x="312" y="127" layer="0" colour="#B3A7A2" size="10.52">
    <point x="319.5" y="135.5" pressure="0.91"/>
    <point x="319.99" y="134.39" pressure="0.91"/>
  </stroke>
  <stroke id="943" atlas="0" sx="1475" sy="166" w="18" h="15" x="295" y="164" layer="0" colour="#4F4B47" size="10.52">
    <point x="302.5" y="171.5" pressure="0.91"/>
    <point x="305.13" y="171.49" pressure="0.91"/>
  </stroke>
  <stroke id="944" atlas="0" sx="1062" sy="113" w="17" h="17" x="250" y="31" layer="0" colour="#655A20" size="10.52">
    <point x="257.5" y="40.5" pressure="0.91"/>
    <point x="259.58" y="38.9" pressure="0.91"/>
  </stroke>
  <stroke id="945" atlas="0" sx="1080" sy="113" w="17" h="17" x="100" y="163" layer="0" colour="#6A331F" size="10.52">
    <point x="109.5" y="172.5" pressure="0.91"/>
    <point x="107.78" y="170.51" pressure="0.91"/>
  </stroke>
  <stroke id="946" atlas="0" sx="1836" sy="38" w="16" h="18" x="43" y="61" layer="0" colour="#C7C1B5" size="10.52">
    <point x="51.5" y="68.5" pressure="0.91"/>
    <point x="50.7" y="71.0" pressure="0.91"/>
  </stroke>
  <stroke id="947" atlas="0" sx="1197" sy="149" w="18" h="16" x="133" y="152" layer="0" colour="#6F7073" size="10.52">
    <point x="143.5" y="160.5" pressure="0.91"/>
    <point x="140.9" y="160.11" pressure="0.91"/>
  </stroke>
  <stroke id="948" atlas="0" sx="1098" sy="113" w="17" h="17" x="58" y="152" layer="0" colour="#DE6D50" size="10.52">
    <point x="65.5" y="159.5" pressure="0.91"/>
    <point x="67.47" y="161.24" pressure="0.91"/>
  </stroke>
  <stroke id="949" atlas="0" sx="1216" sy="149" w="18" h="16" x="242" y="147" layer="0" colour="#504C4A" size="10.52">
    <point x="249.5" y="155.5" pressure="0.91"/>
    <point x="252.11" y="155.21" pressure="0.91"/>
  </stroke>
  <stroke id="950" atlas="0" sx="1235" sy="149" w="18" h="16" x="137" y="15" layer="0" colour="#988669" size="10.52">
    <point x="144.5" y="23.5" pressure="0.91"/>
    <point x="146.95" y="22.54" pressure="0.91"/>
  </stroke>
  <stroke id="951" atlas="0" sx="1116" sy="113" w="17" h="17" x="90" y="186" layer="0" colour="#C27A39" size="10.52">
    <point x="99.5" y="195.5" pressure="0.91"/>
    <point x="97.42" y="193.89" pressure="0.91"/>
  </stroke>
  <stroke id="952" atlas="0" sx="1134" sy="113" w="17" h="17" x="95" y="133" layer="0" colour="#8C898E" size="10.52">
    <point x="102.5" y="140.5" pressure="0.91"/>
    <point x="104.65" y="142.01" pressure="0.91"/>
  </stroke>
  <stroke id="953" atlas="0" sx="1853" sy="38" w="16" h="18" x="278" y="117" layer="0" colour="#9A958C" size="10.52">
    <point x="285.5" y="124.5" pressure="0.91"/>
    <point x="285.88" y="127.1" pressure="0.91"/>
  </stroke>
  <stroke id="954" atlas="0" sx="1254" sy="149" w="18" h="16" x="33" y="194" layer="0" colour="#EF583D" size="10.52">
    <point x="40.5" y="201.5" pressure="0.91"/>
    <point x="43.12" y="201.69" pressure="0.91"/>
  </stroke>
  <stroke id="955" atlas="0" sx="1273" sy="149" w="18" h="16" x="214" y="215" layer="0" colour="#8D423D" size="10.52">
    <point x="221.5" y="222.5" pressure="0.91"/>
    <point x="224.12" y="222.77" pressure="0.91"/>
  </stroke>
  <stroke id="956" atlas="0" sx="1152" sy="113" w="17" h="17" x="109" y="165" layer="0" colour="#1E120C" size="10.52">
    <point x="118.5" y="174.5" pressure="0.91"/>
    <point x="116.37" y="172.95" pressure="0.91"/>
  </stroke>
  <stroke id="957" atlas="0" sx="1170" sy="113" w="17" h="17" x="70" y="179" layer="0" colour="#F04E44" size="10.52">
    <point x="77.5" y="186.5" pressure="0.91"/>
    <point x="79.02" y="188.65" pressure="0.91"/>
  </stroke>
  <stroke id="958" atlas="0" sx="1422" sy="0" w="17" h="18" x="211" y="97" layer="0" colour="#B9AEA9" size="10.52">
    <point x="218.5" y="107.5" pressure="0.91"/>
    <point x="219.88" y="105.26" pressure="0.91"/>
  </stroke>
  <stroke id="959" atlas="0" sx="1292" sy="149" w="18" h="16" x="53" y="89" layer="0" colour="#EBE5E2" size="10.52">
    <point x="63.5" y="97.5" pressure="0.91"/>
    <point x="60.92" y="96.99" pressure="0.91"/>
  </stroke>
  <stroke id="960" atlas="0" sx="1870" sy="38" w="16" h="18" x="166" y="59" layer="0" colour="#443A0F" size="10.52">
    <point x="174.5" y="66.5" pressure="0.91"/>
    <point x="174.0" y="69.08" pressure="0.91"/>
  </stroke>
  <stroke id="961" atlas="0" sx="283" sy="198" w="16" h="11" x="141" y="0" layer="0" colour="#A7A1A2" size="10.52">
    <point x="149.5" y="0.5" pressure="0.91"/>
    <point x="148.99" y="3.08" pressure="0.91"/>
  </stroke>
  <stroke id="962" atlas="0" sx="1887" sy="38" w="16" h="18" x="4" y="42" layer="0" colour="#09081E" size="10.52">
    <point x="12.5" y="52.5" pressure="0.91"/>
    <point x="12.27" y="49.88" pressure="0.91"/>
  </stroke>
  <stroke id="963" atlas="0" sx="1904" sy="38" w="16" h="18" x="144" y="217" layer="0" colour="#E1ADA4" size="10.52">
    <point x="152.5" y="224.5" pressure="0.91"/>
    <point x="152.33" y="227.12" pressure="0.91"/>
  </stroke>
  <stroke id="964" atlas="0" sx="1188" sy="113" w="17" h="17" x="238" y="164" layer="0" colour="#453C35" size="10.52">
    <point x="245.5" y="173.5" pressure="0.91"/>
    <point x="247.51" y="171.8" pressure="0.91"/>
  </stroke>
  <stroke id="965" atlas="0" sx="1921" sy="38" w="16" h="18" x="69" y="82" layer="0" colour="#B1A9A7" size="10.52">
    <point x="77.5" y="89.5" pressure="0.91"/>
    <point x="77.14" y="92.11" pressure="0.91"/>
  </stroke>
  <stroke id="966" atlas="0" sx="42" sy="211" w="9" h="9" x="311" y="231" layer="0" colour="#000000" size="10.52">
    <point x="318.5" y="238.5" pressure="0.91"/>
    <point x="319.99" y="238.5" pressure="0.91"/>
  </stroke>
  <stroke id="967" atlas="0" sx="1206" sy="113" w="17" h="17" x="28" y="212" layer="0" colour="#D76F47" size="10.52">
    <point x="35.5" y="219.5" pressure="0.91"/>
    <point x="37.24" y="221.47" pressure="0.91"/>
  </stroke>
  <stroke id="968" atlas="0" sx="1693" sy="76" w="18" h="17" x="120" y="145" layer="0" colour="#2F2D2C" size="10.52">
    <point x="130.5" y="154.5" pressure="0.91"/>
    <point x="128.2" y="153.23" pressure="0.91"/>
  </stroke>
  <stroke id="969" atlas="0" sx="1938" sy="38" w="16" h="18" x="202" y="145" layer="0" colour="#D0CCD0" size="10.52">
    <point x="209.5" y="152.5" pressure="0.91"/>
    <point x="209.87" y="155.1" pressure="0.91"/>
  </stroke>
  <stroke id="970" atlas="0" sx="1712" sy="76" w="18" h="17" x="123" y="29" layer="0" colour="#886842" size="10.52">
    <point x="130.5" y="36.5" pressure="0.91"/>
    <point x="132.8" y="37.78" pressure="0.91"/>
  </stroke>
  <stroke id="971" atlas="0" sx="1935" sy="198" w="16" h="10" x="137" y="230" layer="0" colour="#A3450E" size="10.52">
    <point x="144.5" y="237.5" pressure="0.91"/>
    <point x="144.87" y="239.99" pressure="0.91"/>
  </stroke>
  <stroke id="972" atlas="0" sx="1955" sy="38" w="16" h="18" x="49" y="41" layer="0" colour="#BBABA7" size="10.52">
    <point x="57.5" y="51.5" pressure="0.91"/>
    <point x="57.11" y="48.9" pressure="0.91"/>
  </stroke>
  <stroke id="973" atlas="0" sx="1440" sy="0" w="17" h="18" x="0" y="197" layer="0" colour="#BFA9AE" size="10.52">
    <point x="9.5" y="207.5" pressure="0.91"/>
    <point x="8.24" y="205.19" pressure="0.91"/>
  </stroke>
  <stroke id="974" atlas="0" sx="1972" sy="38" w="16" h="18" x="297" y="220" layer="0" colour="#000000" size="10.52">
    <point x="305.5" y="230.5" pressure="0.91"/>
    <point x="304.57" y="228.04" pressure="0.91"/>
  </stroke>
  <stroke id="975" atlas="0" sx="1989" sy="38" w="16" h="18" x="63" y="112" layer="0" colour="#C0BBBB" size="10.52">
    <point x="70.5" y="122.5" pressure="0.91"/>
    <point x="71.13" y="119.95" pressure="0.91"/>
  </stroke>
  <stroke id="976" atlas="0" sx="1458" sy="0" w="17" h="18" x="17" y="110" layer="0" colour="#774F57" size="10.52">
    <point x="26.5" y="120.5" pressure="0.91"/>
    <point x="25.15" y="118.24" pressure="0.91"/>
  </stroke>
  <stroke id="977" atlas="0" sx="0" sy="76" w="15" h="18" x="239" y="19" layer="0" colour="#BDAB90" size="10.52">
    <point x="246.5" y="29.5" pressure="0.91"/>
    <point x="246.66" y="26.87" pressure="0.91"/>
  </stroke>
  <stroke id="978" atlas="0" sx="1476" sy="0" w="17" h="18" x="108" y="20" layer="0" colour="#614D40" size="10.52">
    <point x="117.5" y="30.5" pressure="0.91"/>
    <point x="116.07" y="28.29" pressure="0.91"/>
  </stroke>
  <stroke id="979" atlas="0" sx="2001" sy="166" w="18" h="14" x="274" y="0" layer="0" colour="#B6A7A6" size="10.52">
    <point x="284.5" y="6.5" pressure="0.91"/>
    <point x="282.04" y="5.56" pressure="0.91"/>
  </stroke>
  <stroke id="980" atlas="0" sx="1731" sy="76" w="18" h="17" x="228" y="56" layer="0" colour="#E4DEDF" size="10.52">
    <point x="238.5" y="65.5" pressure="0.91"/>
    <point x="236.23" y="64.17" pressure="0.91"/>
  </stroke>
  <stroke id="981" atlas="0" sx="2006" sy="38" w="16" h="18" x="22" y="133" layer="0" colour="#8E7D7B" size="10.52">
    <point x="30.5" y="143.5" pressure="0.91"/>
    <point x="30.31" y="140.88" pressure="0.91"/>
  </stroke>
  <stroke id="982" atlas="0" sx="1311" sy="149" w="18" h="16" x="161" y="186" layer="0" colour="#E34A3B" size="10.52">
    <point x="171.5" y="194.5" pressure="0.91"/>
    <point x="169.06" y="193.52" pressure="0.91"/>
  </stroke>
  <stroke id="983" atlas="0" sx="2023" sy="38" w="16" h="18" x="43" y="86" layer="0" colour="#968887" size="10.52">
    <point x="50.5" y="93.5" pressure="0.91"/>
    <point x="50.97" y="96.09" pressure="0.91"/>
  </stroke>
  <stroke id="984" atlas="0" sx="16" sy="76" w="15" h="18" x="273" y="49" layer="0" colour="#AEAAA9" size="10.52">
    <point x="280.5" y="59.5" pressure="0.91"/>
    <point x="280.55" y="56.87" pressure="0.91"/>
  </stroke>
  <stroke id="985" atlas="0" sx="0" sy="57" w="16" h="18" x="163" y="89" layer="0" colour="#F6F1EC" size="10.52">
    <point x="170.5" y="96.5" pressure="0.91"/>
    <point x="171.36" y="98.98" pressure="0.91"/>
  </stroke>
  <stroke id="986" atlas="0" sx="32" sy="76" w="15" h="18" x="224" y="192" layer="0" colour="#3E3432" size="10.52">
    <point x="231.5" y="202.5" pressure="0.91"/>
    <point x="231.47" y="199.87" pressure="0.91"/>
  </stroke>
  <stroke id="987" atlas="0" sx="1330" sy="149" w="18" h="16" x="142" y="193" layer="0" colour="#6A3C2F" size="10.52">
    <point x="152.5" y="201.5" pressure="0.91"/>
    <point x="149.94" y="200.9" pressure="0.91"/>
  </stroke>
  <stroke id="988" atlas="0" sx="1224" sy="113" w="17" h="17" x="160" y="196" layer="0" colour="#F5A64E" size="10.52">
    <point x="167.5" y="203.5" pressure="0.91"/>
    <point x="169.58" y="205.11" pressure="0.91"/>
  </stroke>
  <stroke id="989" atlas="0" sx="48" sy="76" w="15" h="18" x="82" y="198" layer="0" colour="#BF583C" size="10.52">
    <point x="89.5" y="205.5" pressure="0.91"/>
    <point x="89.35" y="208.13" pressure="0.91"/>
  </stroke>
  <stroke id="990" atlas="0" sx="1242" sy="113" w="17" h="17" x="300" y="129" layer="0" colour="#AC9F9C" size="10.52">
    <point x="307.5" y="138.5" pressure="0.91"/>
    <point x="309.34" y="136.62" pressure="0.91"/>
  </stroke>
  <stroke id="991" atlas="0" sx="1260" sy="113" w="17" h="17" x="10" y="7" layer="0" colour="#1A1627" size="10.52">
    <point x="17.5" y="14.5" pressure="0.91"/>
    <point x="19.12" y="16.58" pressure="0.91"/>
  </stroke>
  <stroke id="992" atlas="0" sx="1750" sy="76" w="18" h="17" x="162" y="157" layer="0" colour="#2F2A2B" size="10.52">
    <point x="169.5" y="166.5" pressure="0.91"/>
    <point x="171.75" y="165.13" pressure="0.91"/>
  </stroke>
  <stroke id="993" atlas="0" sx="17" sy="57" w="16" h="18" x="89" y="109" layer="0" colour="#524F4A" size="10.52">
    <point x="96.5" y="119.5" pressure="0.91"/>
    <point x="96.88" y="116.9" pressure="0.91"/>
  </stroke>
  <stroke id="994" atlas="0" sx="1278" sy="113" w="17" h="17" x="300" y="154" layer="0" colour="#A89F9C" size="10.52">
    <point x="307.5" y="163.5" pressure="0.91"/>
    <point x="309.13" y="161.44" pressure="0.91"/>
  </stroke>
  <stroke id="995" atlas="0" sx="1769" sy="76" w="18" h="17" x="83" y="90" layer="0" colour="#645E68" size="10.52">
    <point x="90.5" y="99.5" pressure="0.91"/>
    <point x="92.67" y="98.02" pressure="0.91"/>
  </stroke>
  <stroke id="996" atlas="0" sx="108" sy="198" w="18" h="11" x="169" y="0" layer="0" colour="#CBC2C1" size="10.52">
    <point x="176.5" y="2.5" pressure="0.91"/>
    <point x="179.11" y="2.86" pressure="0.91"/>
  </stroke>
  <stroke id="997" atlas="0" sx="1494" sy="0" w="17" h="18" x="189" y="174" layer="0" colour="#DB5641" size="10.52">
    <point x="198.5" y="181.5" pressure="0.91"/>
    <point x="197.31" y="183.85" pressure="0.91"/>
  </stroke>
  <stroke id="998" atlas="0" sx="34" sy="57" w="16" h="18" x="125" y="212" layer="0" colour="#BE4C3C" size="10.52">
    <point x="133.5" y="222.5" pressure="0.91"/>
    <point x="133.05" y="219.91" pressure="0.91"/>
  </stroke>
  <stroke id="999" atlas="0" sx="64" sy="76" w="15" h="18" x="257" y="32" layer="0" colour="#5B570D" size="10.52">
    <point x="264.5" y="42.5" pressure="0.91"/>
    <point x="264.47" y="39.87" pressure="0.91"/>
  </stroke>
  <stroke id="1000" atlas="0" sx="1494" sy="166" w="18" h="15" x="76" y="28" layer="0" colour="#DBCBC4" size="10.52">
    <point x="83.5" y="35.5" pressure="0.91"/>
    <point x="86.13" y="35.66" pressure="0.91"/>
  </stroke>
  <stroke id="1001" atlas="0" sx="80" sy="76" w="15" h="18" x="235" y="105" layer="0" colour="#CDCAD2" size="10.52">
    <point x="242.5" y="115.5" pressure="0.91"/>
    <point x="242.51" y="112.87" pressure="0.91"/>
  </stroke>
  <stroke id="1002" atlas="0" sx="51" sy="57" w="16" h="18" x="113" y="65" layer="0" colour="#EBD8BC" size="10.52">
    <point x="121.5" y="72.5" pressure="0.91"/>
    <point x="120.59" y="74.97" pressure="0.91"/>
  </stroke>
  <stroke id="1003" atlas="0" sx="1296" sy="113" w="17" h="17" x="59" y="69" layer="0" colour="#C6BEB6" size="10.52">
    <point x="68.5" y="76.5" pressure="0.91"/>
    <point x="66.48" y="78.18" pressure="0.91"/>
  </stroke>
  <stroke id="1004" atlas="0" sx="1512" sy="0" w="17" h="18" x="246" y="21" layer="0" colour="#77662B" size="10.52">
    <point x="255.5" y="31.5" pressure="0.91"/>
    <point x="254.23" y="29.2" pressure="0.91"/>
  </stroke>
  <stroke id="1005" atlas="0" sx="1513" sy="166" w="18" h="15" x="291" y="184" layer="0" colour="#000000" size="10.52">
    <point x="298.5" y="191.5" pressure="0.91"/>
    <point x="301.13" y="191.5" pressure="0.91"/>
  </stroke>
  <stroke id="1006" atlas="0" sx="228" sy="211" w="13" h="8" x="0" y="0" layer="0" colour="#7E7880" size="10.52">
    <point x="5.5" y="0.5" pressure="0.91"/>
    <point x="5.45" y="0.0" pressure="0.91"/>
  </stroke>
  <stroke id="1007" atlas="0" sx="1314" sy="113" w="17" h="17" x="142" y="203" layer="0" colour="#953F33" size="10.52">
    <point x="151.5" y="210.5" pressure="0.91"/>
    <point x="149.61" y="212.33" pressure="0.91"/>
  </stroke>
  <stroke id="1008" atlas="0" sx="1532" sy="166" w="18" h="15" x="49" y="70" layer="0" colour="#A39B94" size="10.52">
    <point x="59.5" y="77.5" pressure="0.91"/>
    <point x="56.87" y="77.43" pressure="0.91"/>
  </stroke>
  <stroke id="1009" atlas="0" sx="1551" sy="166" w="18" h="15" x="301" y="183" layer="0" colour="#000000" size="10.52">
    <point x="308.5" y="190.5" pressure="0.91"/>
    <point x="311.13" y="190.5" pressure="0.91"/>
  </stroke>
  <stroke id="1010" atlas="0" sx="14" sy="131" w="12" h="17" x="0" y="131" layer="0" colour="#B1747E" size="10.52">
    <point x="2.5" y="138.5" pressure="0.91"/>
    <point x="4.52" y="140.18" pressure="0.91"/>
  </stroke>
  <stroke id="1011" atlas="0" sx="1530" sy="0" w="17" h="18" x="210" y="190" layer="0" colour="#EA5242" size="10.52">
    <point x="217.5" y="197.5" pressure="0.91"/>
    <point x="218.96" y="199.69" pressure="0.91"/>
  </stroke>
  <stroke id="1012" atlas="0" sx="1952" sy="198" w="16" h="10" x="251" y="0" layer="0" colour="#8C4710" size="10.52">
    <point x="258.5" y="2.5" pressure="0.91"/>
    <point x="258.93" y="0.0" pressure="0.91"/>
  </stroke>
  <stroke id="1013" atlas="0" sx="68" sy="57" w="16" h="18" x="252" y="72" layer="0" colour="#17120C" size="10.52">
    <point x="259.5" y="82.5" pressure="0.91"/>
    <point x="260.0" y="79.92" pressure="0.91"/>
  </stroke>
  <stroke id="1014" atlas="0" sx="85" sy="57" w="16" h="18" x="137" y="72" layer="0" colour="#896B55" size="10.52">
    <point x="145.5" y="82.5" pressure="0.91"/>
    <point x="145.33" y="79.88" pressure="0.91"/>
  </stroke>
  <stroke id="1015" atlas="0" sx="102" sy="57" w="16" h="18" x="177" y="132" layer="0" colour="#524A4E" size="10.52">
    <point x="184.5" y="139.5" pressure="0.91"/>
    <point x="185.35" y="141.99" pressure="0.91"/>
  </stroke>
  <stroke id="1016" atlas="0" sx="2011" sy="113" w="15" h="17" x="0" y="4" layer="0" colour="#453561" size="10.52">
    <point x="5.5" y="13.5" pressure="0.91"/>
    <point x="7.62" y="11.95" pressure="0.91"/>
  </stroke>
  <stroke id="1017" atlas="0" sx="1332" sy="113" w="17" h="17" x="105" y="43" layer="0" colour="#5F4221" size="10.52">
    <point x="112.5" y="50.5" pressure="0.91"/>
    <point x="114.48" y="52.23" pressure="0.91"/>
  </stroke>
  <stroke id="1018" atlas="0" sx="1349" sy="149" w="18" h="16" x="63" y="173" layer="0" colour="#EB9A3F" size="10.52">
    <point x="70.5" y="181.5" pressure="0.91"/>
    <point x="72.91" y="180.44" pressure="0.91"/>
  </stroke>
  <stroke id="1019" atlas="0" sx="1548" sy="0" w="17" h="18" x="181" y="2" layer="0" colour="#CFC1C0" size="10.52">
    <point x="190.5" y="9.5" pressure="0.91"/>
    <point x="189.18" y="11.77" pressure="0.91"/>
  </stroke>
  <stroke id="1020" atlas="0" sx="1368" sy="149" w="18" h="16" x="247" y="210" layer="0" colour="#E5E1E0" size="10.52">
    <point x="257.5" y="218.5" pressure="0.91"/>
    <point x="254.88" y="218.27" pressure="0.91"/>
  </stroke>
  <stroke id="1021" atlas="0" sx="1350" sy="113" w="17" h="17" x="108" y="9" layer="0" colour="#C4B8B2" size="10.52">
    <point x="115.5" y="18.5" pressure="0.91"/>
    <point x="117.22" y="16.51" pressure="0.91"/>
  </stroke>
  <stroke id="1022" atlas="0" sx="119" sy="57" w="16" h="18" x="231" y="191" layer="0" colour="#1E1E1E" size="10.52">
    <point x="239.5" y="201.5" pressure="0.91"/>
    <point x="239.31" y="198.88" pressure="0.91"/>
  </stroke>
  <stroke id="1023" atlas="0" sx="136" sy="57" w="16" h="18" x="64" y="35" layer="0" colour="#B0A99C" size="10.52">
    <point x="72.5" y="42.5" pressure="0.91"/>
    <point x="71.47" y="44.92" pressure="0.91"/>
  </stroke>
  <stroke id="1024" atlas="0" sx="1387" sy="149" w="18" h="16" x="248" y="179" layer="0" colour="#190400" size="10.52">
    <point x="255.5" y="187.5" pressure="0.91"/>
    <point x="258.04" y="186.82" pressure="0.91"/>
  </stroke>
  <stroke id="1025" atlas="0" sx="96" sy="76" w="15" h="18" x="84" y="191" layer="0" colour="#DF664C" size="10.52">
    <point x="91.5" y="198.5" pressure="0.91"/>
    <point x="91.38" y="201.13" pressure="0.91"/>
  </stroke>
  <stroke id="1026" atlas="0" sx="1406" sy="149" w="18" h="16" x="157" y="98" layer="0" colour="#E7DADC" size="10.52">
    <point x="167.5" y="105.5" pressure="0.91"/>
    <point x="164.94" y="106.1" pressure="0.91"/>
  </stroke>
  <stroke id="1027" atlas="0" sx="1368" sy="113" w="17" h="17" x="173" y="138" layer="0" colour="#5E5554" size="10.52">
    <point x="182.5" y="145.5" pressure="0.91"/>
    <point x="180.38" y="147.05" pressure="0.91"/>
  </stroke>
  <stroke id="1028" atlas="0" sx="153" sy="57" w="16" h="18" x="177" y="48" layer="0" colour="#6F5037" size="10.52">
    <point x="185.5" y="55.5" pressure="0.91"/>
    <point x="185.22" y="58.11" pressure="0.91"/>
  </stroke>
  <stroke id="1029" atlas="0" sx="598" sy="76" w="10" h="18" x="0" y="119" layer="0" colour="#C2B9BE" size="10.52">
    <point x="0.5" y="126.5" pressure="0.91"/>
    <point x="1.76" y="128.81" pressure="0.91"/>
  </stroke>
  <stroke id="1030" atlas="0" sx="170" sy="57" w="16" h="18" x="278" y="46" layer="0" colour="#908F8F" size="10.52">
    <point x="286.5" y="53.5" pressure="0.91"/>
    <point x="286.08" y="56.1" pressure="0.91"/>
  </stroke>
  <stroke id="1031" atlas="0" sx="1788" sy="76" w="18" h="17" x="105" y="173" layer="0" colour="#994523" size="10.52">
    <point x="115.5" y="182.5" pressure="0.91"/>
    <point x="113.27" y="181.11" pressure="0.91"/>
  </stroke>
  <stroke id="1032" atlas="0" sx="1570" sy="166" w="18" h="15" x="209" y="80" layer="0" colour="#ECDED5" size="10.52">
    <point x="219.5" y="87.5" pressure="0.91"/>
    <point x="216.87" y="87.35" pressure="0.91"/>
  </stroke>
  <stroke id="1033" atlas="0" sx="187" sy="57" w="16" h="18" x="93" y="200" layer="0" colour="#CD8B4A" size="10.52">
    <point x="100.5" y="210.5" pressure="0.91"/>
    <point x="101.32" y="208.0" pressure="0.91"/>
  </stroke>
  <stroke id="1034" atlas="0" sx="204" sy="57" w="16" h="18" x="188" y="163" layer="0" colour="#E8523D" size="10.52">
    <point x="195.5" y="170.5" pressure="0.91"/>
    <point x="195.9" y="173.1" pressure="0.91"/>
  </stroke>
  <stroke id="1035" atlas="0" sx="1386" sy="113" w="17" h="17" x="204" y="134" layer="0" colour="#D7D6DA" size="10.52">
    <point x="211.5" y="141.5" pressure="0.91"/>
    <point x="213.09" y="143.59" pressure="0.91"/>
  </stroke>
  <stroke id="1036" atlas="0" sx="1807" sy="76" w="18" h="17" x="44" y="2" layer="0" colour="#969393" size="10.52">
    <point x="54.5" y="9.5" pressure="0.91"/>
    <point x="52.22" y="10.81" pressure="0.91"/>
  </stroke>
  <stroke id="1037" atlas="0" sx="1566" sy="0" w="17" h="18" x="302" y="52" layer="0" colour="#B1AEB3" size="10.52">
    <point x="311.5" y="62.5" pressure="0.91"/>
    <point x="310.09" y="60.28" pressure="0.91"/>
  </stroke>
  <stroke id="1038" atlas="0" sx="1425" sy="149" w="18" h="16" x="132" y="98" layer="0" colour="#BD988D" size="10.52">
    <point x="139.5" y="106.5" pressure="0.91"/>
    <point x="141.96" y="105.58" pressure="0.91"/>
  </stroke>
  <stroke id="1039" atlas="0" sx="1444" sy="149" w="18" h="16" x="130" y="201" layer="0" colour="#DF3B41" size="10.52">
    <point x="140.5" y="208.5" pressure="0.91"/>
    <point x="137.91" y="208.96" pressure="0.91"/>
  </stroke>
  <stroke id="1040" atlas="0" sx="221" sy="57" w="16" h="18" x="210" y="196" layer="0" colour="#EE2F32" size="10.52">
    <point x="217.5" y="203.5" pressure="0.91"/>
    <point x="218.64" y="205.87" pressure="0.91"/>
  </stroke>
  <stroke id="1041" atlas="0" sx="1463" sy="149" w="18" h="16" x="290" y="166" layer="0" colour="#1C1818" size="10.52">
    <point x="297.5" y="174.5" pressure="0.91"/>
    <point x="299.92" y="173.48" pressure="0.91"/>
  </stroke>
  <stroke id="1042" atlas="0" sx="1865" sy="198" w="17" h="10" x="288" y="0" layer="0" colour="#706662" size="10.52">
    <point x="297.5" y="2.5" pressure="0.91"/>
    <point x="296.2" y="0.21" pressure="0.91"/>
  </stroke>
  <stroke id="1043" atlas="0" sx="1589" sy="166" w="18" h="15" x="259" y="190" layer="0" colour="#262626" size="10.52">
    <point x="266.5" y="197.5" pressure="0.91"/>
    <point x="269.13" y="197.5" pressure="0.91"/>
  </stroke>
  <stroke id="1044" atlas="0" sx="112" sy="76" w="15" h="18" x="273" y="27" layer="0" colour="#CCC8C6" size="10.52">
    <point x="280.5" y="37.5" pressure="0.91"/>
    <point x="280.58" y="34.87" pressure="0.91"/>
  </stroke>
  <stroke id="1045" atlas="0" sx="1404" sy="113" w="17" h="17" x="154" y="205" layer="0" colour="#C2B5A8" size="10.52">
    <point x="163.5" y="214.5" pressure="0.91"/>
    <point x="161.75" y="212.54" pressure="0.91"/>
  </stroke>
  <stroke id="1046" atlas="0" sx="238" sy="57" w="16" h="18" x="216" y="157" layer="0" colour="#D5CDC8" size="10.52">
    <point x="223.5" y="167.5" pressure="0.91"/>
    <point x="223.91" y="164.9" pressure="0.91"/>
  </stroke>
  <stroke id="1047" atlas="0" sx="1482" sy="149" w="18" h="16" x="224" y="131" layer="0" colour="#C6C2C7" size="10.52">
    <point x="231.5" y="138.5" pressure="0.91"/>
    <point x="234.07" y="139.05" pressure="0.91"/>
  </stroke>
  <stroke id="1048" atlas="0" sx="1422" sy="113" w="17" h="17" x="173" y="164" layer="0" colour="#411114" size="10.52">
    <point x="180.5" y="171.5" pressure="0.91"/>
    <point x="182.29" y="173.43" pressure="0.91"/>
  </stroke>
  <stroke id="1049" atlas="0" sx="255" sy="57" w="16" h="18" x="61" y="56" layer="0" colour="#D4CBC4" size="10.52">
    <point x="68.5" y="63.5" pressure="0.91"/>
    <point x="69.37" y="65.98" pressure="0.91"/>
  </stroke>
  <stroke id="1050" atlas="0" sx="128" sy="76" w="15" h="18" x="62" y="122" layer="0" colour="#DB716C" size="10.52">
    <point x="69.5" y="132.5" pressure="0.91"/>
    <point x="69.65" y="129.87" pressure="0.91"/>
  </stroke>
  <stroke id="1051" atlas="0" sx="1440" sy="113" w="17" h="17" x="154" y="60" layer="0" colour="#A3806D" size="10.52">
    <point x="163.5" y="69.5" pressure="0.91"/>
    <point x="161.42" y="67.9" pressure="0.91"/>
  </stroke>
  <stroke id="1052" atlas="0" sx="1458" sy="113" w="17" h="17" x="288" y="102" layer="0" colour="#A39F96" size="10.52">
    <point x="295.5" y="111.5" pressure="0.91"/>
    <point x="297.51" y="109.8" pressure="0.91"/>
  </stroke>
  <stroke id="1053" atlas="0" sx="1826" sy="76" w="18" h="17" x="4" y="74" layer="0" colour="#25104D" size="10.52">
    <point x="11.5" y="81.5" pressure="0.91"/>
    <point x="13.77" y="82.83" pressure="0.91"/>
  </stroke>
  <stroke id="1054" atlas="0" sx="1476" sy="113" w="17" h="17" x="289" y="128" layer="0" colour="#DDD2C9" size="10.52">
    <point x="296.5" y="137.5" pressure="0.91"/>
    <point x="298.41" y="135.69" pressure="0.91"/>
  </stroke>
  <stroke id="1055" atlas="0" sx="1494" sy="113" w="17" h="17" x="165" y="145" layer="0" colour="#837F76" size="10.52">
    <point x="174.5" y="154.5" pressure="0.91"/>
    <point x="172.58" y="152.7" pressure="0.91"/>
  </stroke>
  <stroke id="1056" atlas="0" sx="144" sy="76" w="15" h="18" x="286" y="110" layer="0" colour="#9E9A91" size="10.52">
    <point x="293.5" y="120.5" pressure="0.91"/>
    <point x="293.54" y="117.87" pressure="0.91"/>
  </stroke>
  <stroke id="1057" atlas="0" sx="272" sy="57" w="16" h="18" x="125" y="20" layer="0" colour="#AF8765" size="10.52">
    <point x="132.5" y="27.5" pressure="0.91"/>
    <point x="132.69" y="30.12" pressure="0.91"/>
  </stroke>
  <stroke id="1058" atlas="0" sx="1608" sy="166" w="18" h="15" x="241" y="214" layer="0" colour="#DADAD8" size="10.52">
    <point x="248.5" y="221.5" pressure="0.91"/>
    <point x="251.13" y="221.47" pressure="0.91"/>
  </stroke>
  <stroke id="1059" atlas="0" sx="160" sy="76" w="15" h="18" x="222" y="202" layer="0" colour="#3E2928" size="10.52">
    <point x="229.5" y="212.5" pressure="0.91"/>
    <point x="229.63" y="209.87" pressure="0.91"/>
  </stroke>
  <stroke id="1060" atlas="0" sx="1501" sy="149" w="18" h="16" x="70" y="190" layer="0" colour="#EE3B42" size="10.52">
    <point x="77.5" y="197.5" pressure="0.91"/>
    <point x="80.01" y="198.29" pressure="0.91"/>
  </stroke>
  <stroke id="1061" atlas="0" sx="1627" sy="166" w="18" h="15" x="11" y="59" layer="0" colour="#140727" size="10.52">
    <point x="21.5" y="66.5" pressure="0.91"/>
    <point x="18.87" y="66.64" pressure="0.91"/>
  </stroke>
  <stroke id="1062" atlas="0" sx="1584" sy="0" w="17" h="18" x="163" y="119" layer="0" colour="#1E1A19" size="10.52">
    <point x="170.5" y="126.5" pressure="0.91"/>
    <point x="171.96" y="128.69" pressure="0.91"/>
  </stroke>
  <stroke id="1063" atlas="0" sx="1845" sy="76" w="18" h="17" x="227" y="219" layer="0" colour="#CCC9C8" size="10.52">
    <point x="237.5" y="226.5" pressure="0.91"/>
    <point x="235.23" y="227.82" pressure="0.91"/>
  </stroke>
  <stroke id="1064" atlas="0" sx="289" sy="57" w="16" h="18" x="267" y="142" layer="0" colour="#635D5B" size="10.52">
    <point x="275.5" y="152.5" pressure="0.91"/>
    <point x="274.96" y="149.93" pressure="0.91"/>
  </stroke>
  <stroke id="1065" atlas="0" sx="1646" sy="166" w="18" h="15" x="213" y="72" layer="0" colour="#D0C2BD" size="10.52">
    <point x="223.5" y="79.5" pressure="0.91"/>
    <point x="220.87" y="79.51" pressure="0.91"/>
  </stroke>
  <stroke id="1066" atlas="0" sx="1665" sy="166" w="18" h="15" x="279" y="199" layer="0" colour="#000000" size="10.52">
    <point x="286.5" y="206.5" pressure="0.91"/>
    <point x="289.13" y="206.5" pressure="0.91"/>
  </stroke>
  <stroke id="1067" atlas="0" sx="306" sy="57" w="16" h="18" x="48" y="125" layer="0" colour="#641C17" size="10.52">
    <point x="55.5" y="132.5" pressure="0.91"/>
    <point x="56.06" y="135.07" pressure="0.91"/>
  </stroke>
  <stroke id="1068" atlas="0" sx="323" sy="57" w="16" h="18" x="159" y="21" layer="0" colour="#6A6929" size="10.52">
    <point x="166.5" y="31.5" pressure="0.91"/>
    <point x="167.55" y="29.09" pressure="0.91"/>
  </stroke>
  <stroke id="1069" atlas="0" sx="1520" sy="149" w="18" h="16" x="120" y="10" layer="0" colour="#7D724E" size="10.52">
    <point x="127.5" y="17.5" pressure="0.91"/>
    <point x="130.06" y="18.11" pressure="0.91"/>
  </stroke>
  <stroke id="1070" atlas="0" sx="1864" sy="76" w="18" h="17" x="285" y="134" layer="0" colour="#958A88" size="10.52">
    <point x="292.5" y="143.5" pressure="0.91"/>
    <point x="294.84" y="142.3" pressure="0.91"/>
  </stroke>
  <stroke id="1071" atlas="0" sx="1512" sy="113" w="17" h="17" x="41" y="214" layer="0" colour="#C04244" size="10.52">
    <point x="48.5" y="223.5" pressure="0.91"/>
    <point x="50.35" y="221.63" pressure="0.91"/>
  </stroke>
  <stroke id="1072" atlas="0" sx="1539" sy="149" w="18" h="16" x="150" y="37" layer="0" colour="#926E4D" size="10.52">
    <point x="157.5" y="45.5" pressure="0.91"/>
    <point x="159.89" y="44.41" pressure="0.91"/>
  </stroke>
  <stroke id="1073" atlas="0" sx="1558" sy="149" w="18" h="16" x="178" y="206" layer="0" colour="#E38680" size="10.52">
    <point x="188.5" y="213.5" pressure="0.91"/>
    <point x="186.01" y="214.35" pressure="0.91"/>
  </stroke>
  <stroke id="1074" atlas="0" sx="340" sy="57" w="16" h="18" x="73" y="144" layer="0" colour="#C53D34" size="10.52">
    <point x="81.5" y="154.5" pressure="0.91"/>
    <point x="81.15" y="151.89" pressure="0.91"/>
  </stroke>
  <stroke id="1075" atlas="0" sx="357" sy="57" w="16" h="18" x="19" y="76" layer="0" colour="#570A16" size="10.52">
    <point x="26.5" y="83.5" pressure="0.91"/>
    <point x="27.58" y="85.9" pressure="0.91"/>
  </stroke>
  <stroke id="1076" atlas="0" sx="1684" sy="166" w="18" h="15" x="121" y="42" layer="0" colour="#8C6456" size="10.52">
    <point x="131.5" y="49.5" pressure="0.91"/>
    <point x="128.87" y="49.6" pressure="0.91"/>
  </stroke>
  <stroke id="1077" atlas="0" sx="374" sy="57" w="16" h="18" x="90" y="1" layer="0" colour="#A9A39E" size="10.52">
    <point x="98.5" y="8.5" pressure="0.91"/>
    <point x="97.63" y="10.98" pressure="0.91"/>
  </stroke>
  <stroke id="1078" atlas="0" sx="391" sy="57" w="16" h="18" x="31" y="216" layer="0" colour="#E54245" size="10.52">
    <point x="39.5" y="226.5" pressure="0.91"/>
    <point x="38.94" y="223.93" pressure="0.91"/>
  </stroke>
  <stroke id="1079" atlas="0" sx="408" sy="57" w="16" h="18" x="304" y="141" layer="0" colour="#B0A4A1" size="10.52">
    <point x="311.5" y="151.5" pressure="0.91"/>
    <point x="311.91" y="148.9" pressure="0.91"/>
  </stroke>
  <stroke id="1080" atlas="0" sx="488" sy="183" w="16" h="12" x="17" y="0" layer="0" colour="#655D64" size="10.52">
    <point x="25.5" y="1.5" pressure="0.91"/>
    <point x="24.82" y="4.04" pressure="0.91"/>
  </stroke>
  <stroke id="1081" atlas="0" sx="425" sy="57" w="16" h="18" x="102" y="51" layer="0" colour="#704123" size="10.52">
    <point x="110.5" y="58.5" pressure="0.91"/>
    <point x="109.82" y="61.04" pressure="0.91"/>
  </stroke>
  <stroke id="1082" atlas="0" sx="442" sy="57" w="16" h="18" x="277" y="71" layer="0" colour="#999590" size="10.52">
    <point x="285.5" y="78.5" pressure="0.91"/>
    <point x="285.33" y="81.12" pressure="0.91"/>
  </stroke>
  <stroke id="1083" atlas="0" sx="459" sy="57" w="16" h="18" x="49" y="85" layer="0" colour="#C4BFB7" size="10.52">
    <point x="57.5" y="92.5" pressure="0.91"/>
    <point x="56.47" y="94.92" pressure="0.91"/>
  </stroke>
  <stroke id="1084" atlas="0" sx="1530" sy="113" w="17" h="17" x="53" y="25" layer="0" colour="#A79E92" size="10.52">
    <point x="60.5" y="32.5" pressure="0.91"/>
    <point x="62.36" y="34.36" pressure="0.91"/>
  </stroke>
  <stroke id="1085" atlas="0" sx="1602" sy="0" w="17" h="18" x="171" y="215" layer="0" colour="#5C485D" size="10.52">
    <point x="178.5" y="225.5" pressure="0.91"/>
    <point x="179.77" y="223.2" pressure="0.91"/>
  </stroke>
  <stroke id="1086" atlas="0" sx="1620" sy="0" w="17" h="18" x="219" y="1" layer="0" colour="#D2C9C4" size="10.52">
    <point x="228.5" y="11.5" pressure="0.91"/>
    <point x="227.26" y="9.18" pressure="0.91"/>
  </stroke>
  <stroke id="1087" atlas="0" sx="476" sy="57" w="16" h="18" x="177" y="30" layer="0" colour="#7E6E5D" size="10.52">
    <point x="184.5" y="37.5" pressure="0.91"/>
    <point x="185.25" y="40.02" pressure="0.91"/>
  </stroke>
  <stroke id="1088" atlas="0" sx="1577" sy="149" w="18" h="16" x="248" y="120" layer="0" colour="#706C6A" size="10.52">
    <point x="255.5" y="127.5" pressure="0.91"/>
    <point x="257.97" y="128.41" pressure="0.91"/>
  </stroke>
  <stroke id="1089" atlas="0" sx="1548" sy="113" w="17" h="17" x="223" y="24" layer="0" colour="#C7BBB6" size="10.52">
    <point x="230.5" y="31.5" pressure="0.91"/>
    <point x="232.49" y="33.22" pressure="0.91"/>
  </stroke>
  <stroke id="1090" atlas="0" sx="176" sy="76" w="15" h="18" x="245" y="85" layer="0" colour="#A6A39F" size="10.52">
    <point x="252.5" y="95.5" pressure="0.91"/>
    <point x="252.5" y="92.87" pressure="0.91"/>
  </stroke>
  <stroke id="1091" atlas="0" sx="1596" sy="149" w="18" h="16" x="118" y="27" layer="0" colour="#887544" size="10.52">
    <point x="125.5" y="35.5" pressure="0.91"/>
    <point x="127.94" y="34.53" pressure="0.91"/>
  </stroke>
  <stroke id="1092" atlas="0" sx="493" sy="57" w="16" h="18" x="10" y="190" layer="0" colour="#581A11" size="10.52">
    <point x="18.5" y="197.5" pressure="0.91"/>
    <point x="17.77" y="200.03" pressure="0.91"/>
  </stroke>
  <stroke id="1093" atlas="0" sx="510" sy="57" w="16" h="18" x="226" y="71" layer="0" colour="#D0C5C5" size="10.52">
    <point x="234.5" y="78.5" pressure="0.91"/>
    <point x="234.05" y="81.09" pressure="0.91"/>
  </stroke>
  <stroke id="1094" atlas="0" sx="1615" sy="149" w="18" h="16" x="253" y="216" layer="0" colour="#CECDCA" size="10.52">
    <point x="260.5" y="223.5" pressure="0.91"/>
    <point x="262.93" y="224.51" pressure="0.91"/>
  </stroke>
  <stroke id="1095" atlas="0" sx="527" sy="57" w="16" h="18" x="24" y="92" layer="0" colour="#5F091B" size="10.52">
    <point x="31.5" y="99.5" pressure="0.91"/>
    <point x="31.8" y="102.11" pressure="0.91"/>
  </stroke>
  <stroke id="1096" atlas="0" sx="1566" sy="113" w="17" h="17" x="99" y="198" layer="0" colour="#FF8252" size="10.52">
    <point x="108.5" y="207.5" pressure="0.91"/>
    <point x="106.95" y="205.38" pressure="0.91"/>
  </stroke>
  <stroke id="1097" atlas="0" sx="1638" sy="0" w="17" h="18" x="109" y="72" layer="0" colour="#BEAA88" size="10.52">
    <point x="116.5" y="79.5" pressure="0.91"/>
    <point x="117.9" y="81.72" pressure="0.91"/>
  </stroke>
  <stroke id="1098" atlas="0" sx="1584" sy="113" w="17" h="17" x="159" y="142" layer="0" colour="#3F3E40" size="10.52">
    <point x="168.5" y="149.5" pressure="0.91"/>
    <point x="166.85" y="151.54" pressure="0.91"/>
  </stroke>
  <stroke id="1099" atlas="0" sx="505" sy="183" w="16" h="12" x="23" y="228" layer="0" colour="#D86E50" size="10.52">
    <point x="31.5" y="238.5" pressure="0.91"/>
    <point x="30.82" y="235.96" pressure="0.91"/>
  </stroke>
  <stroke id="1100" atlas="0" sx="1602" sy="113" w="17" h="17" x="32" y="78" layer="0" colour="#9F8485" size="10.52">
    <point x="39.5" y="85.5" pressure="0.91"/>
    <point x="41.05" y="87.63" pressure="0.91"/>
  </stroke>
  <stroke id="1101" atlas="0" sx="83" sy="131" w="9" h="17" x="311" y="104" layer="0" colour="#A5A199" size="10.52">
    <point x="318.5" y="113.5" pressure="0.91"/>
    <point x="319.99" y="112.1" pressure="0.91"/>
  </stroke>
  <stroke id="1102" atlas="0" sx="544" sy="57" w="16" h="18" x="140" y="78" layer="0" colour="#C5967A" size="10.52">
    <point x="148.5" y="88.5" pressure="0.91"/>
    <point x="147.83" y="85.96" pressure="0.91"/>
  </stroke>
  <stroke id="1103" atlas="0" sx="1620" sy="113" w="17" h="17" x="296" y="7" layer="0" colour="#998F8F" size="10.52">
    <point x="305.5" y="16.5" pressure="0.91"/>
    <point x="303.72" y="14.56" pressure="0.91"/>
  </stroke>
  <stroke id="1104" atlas="0" sx="561" sy="57" w="16" h="18" x="22" y="82" layer="0" colour="#860C25" size="10.52">
    <point x="29.5" y="89.5" pressure="0.91"/>
    <point x="30.36" y="91.98" pressure="0.91"/>
  </stroke>
  <stroke id="1105" atlas="0" sx="578" sy="57" w="16" h="18" x="144" y="127" layer="0" colour="#020101" size="10.52">
    <point x="151.5" y="137.5" pressure="0.91"/>
    <point x="152.42" y="135.04" pressure="0.91"/>
  </stroke>
  <stroke id="1106" atlas="0" sx="1634" sy="149" w="18" h="16" x="231" y="210" layer="0" colour="#AAA8A4" size="10.52">
    <point x="241.5" y="217.5" pressure="0.91"/>
    <point x="239.0" y="218.31" pressure="0.91"/>
  </stroke>
  <stroke id="1107" atlas="0" sx="595" sy="57" w="16" h="18" x="269" y="123" layer="0" colour="#D4D4DC" size="10.52">
    <point x="277.5" y="133.5" pressure="0.91"/>
    <point x="276.61" y="131.02" pressure="0.91"/>
  </stroke>
  <stroke id="1108" atlas="0" sx="1653" sy="149" w="18" h="16" x="165" y="132" layer="0" colour="#362F2B" size="10.52">
    <point x="175.5" y="140.5" pressure="0.91"/>
    <point x="172.94" y="139.89" pressure="0.91"/>
  </stroke>
  <stroke id="1109" atlas="0" sx="1672" sy="149" w="18" h="16" x="49" y="217" layer="0" colour="#ED6643" size="10.52">
    <point x="56.5" y="225.5" pressure="0.91"/>
    <point x="58.99" y="224.65" pressure="0.91"/>
  </stroke>
  <stroke id="1110" atlas="0" sx="1691" sy="149" w="18" h="16" x="294" y="175" layer="0" colour="#1F1F1F" size="10.52">
    <point x="301.5" y="183.5" pressure="0.91"/>
    <point x="304.05" y="182.87" pressure="0.91"/>
  </stroke>
  <stroke id="1111" atlas="0" sx="1710" sy="149" w="18" h="16" x="172" y="155" layer="0" colour="#5D4D55" size="10.52">
    <point x="179.5" y="162.5" pressure="0.91"/>
    <point x="182.05" y="163.16" pressure="0.91"/>
  </stroke>
  <stroke id="1112" atlas="0" sx="1703" sy="166" w="18" h="15" x="234" y="141" layer="0" colour="#A49E9B" size="10.52">
    <point x="241.5" y="148.5" pressure="0.91"/>
    <point x="244.13" y="148.56" pressure="0.91"/>
  </stroke>
  <stroke id="1113" atlas="0" sx="1638" sy="113" w="17" h="17" x="148" y="6" layer="0" colour="#A4836F" size="10.52">
    <point x="155.5" y="15.5" pressure="0.91"/>
    <point x="157.09" y="13.4" pressure="0.91"/>
  </stroke>
  <stroke id="1114" atlas="0" sx="1656" sy="0" w="17" h="18" x="181" y="127" layer="0" colour="#BCB0B0" size="10.52">
    <point x="188.5" y="134.5" pressure="0.91"/>
    <point x="189.83" y="136.77" pressure="0.91"/>
  </stroke>
  <stroke id="1115" atlas="0" sx="2007" sy="198" w="18" h="9" x="11" y="231" layer="0" colour="#EB796C" size="10.52">
    <point x="18.5" y="239.5" pressure="0.91"/>
    <point x="21.06" y="238.91" pressure="0.91"/>
  </stroke>
  <stroke id="1116" atlas="0" sx="612" sy="57" w="16" h="18" x="0" y="29" layer="0" colour="#373776" size="10.52">
    <point x="8.5" y="39.5" pressure="0.91"/>
    <point x="7.94" y="36.93" pressure="0.91"/>
  </stroke>
  <stroke id="1117" atlas="0" sx="629" sy="57" w="16" h="18" x="0" y="212" layer="0" colour="#E6D5E1" size="10.52">
    <point x="7.5" y="222.5" pressure="0.91"/>
    <point x="7.76" y="219.88" pressure="0.91"/>
  </stroke>
  <stroke id="1118" atlas="0" sx="646" sy="57" w="16" h="18" x="175" y="59" layer="0" colour="#6C533E" size="10.52">
    <point x="183.5" y="66.5" pressure="0.91"/>
    <point x="182.74" y="69.02" pressure="0.91"/>
  </stroke>
  <stroke id="1119" atlas="0" sx="1883" sy="76" w="18" h="17" x="302" y="34" layer="0" colour="#B2B2B4" size="10.52">
    <point x="312.5" y="43.5" pressure="0.91"/>
    <point x="310.32" y="42.03" pressure="0.91"/>
  </stroke>
  <stroke id="1120" atlas="0" sx="1674" sy="0" w="17" h="18" x="129" y="190" layer="0" colour="#D76D2D" size="10.52">
    <point x="136.5" y="197.5" pressure="0.91"/>
    <point x="137.8" y="199.79" pressure="0.91"/>
  </stroke>
  <stroke id="1121" atlas="0" sx="1729" sy="149" w="18" h="16" x="92" y="84" layer="0" colour="#AAA3AA" size="10.52">
    <point x="99.5" y="92.5" pressure="0.91"/>
    <point x="102.09" y="92.04" pressure="0.91"/>
  </stroke>
  <stroke id="1122" atlas="0" sx="663" sy="57" w="16" h="18" x="153" y="14" layer="0" colour="#786E40" size="10.52">
    <point x="160.5" y="24.5" pressure="0.91"/>
    <point x="160.74" y="21.88" pressure="0.91"/>
  </stroke>
  <stroke id="1123" atlas="0" sx="1692" sy="0" w="17" h="18" x="143" y="54" layer="0" colour="#957865" size="10.52">
    <point x="152.5" y="64.5" pressure="0.91"/>
    <point x="151.02" y="62.33" pressure="0.91"/>
  </stroke>
  <stroke id="1124" atlas="0" sx="1748" sy="149" w="18" h="16" x="107" y="85" layer="0" colour="#C6B9A6" size="10.52">
    <point x="114.5" y="92.5" pressure="0.91"/>
    <point x="117.05" y="93.13" pressure="0.91"/>
  </stroke>
  <stroke id="1125" atlas="0" sx="192" sy="76" w="15" h="18" x="6" y="174" layer="0" colour="#750C11" size="10.52">
    <point x="13.5" y="184.5" pressure="0.91"/>
    <point x="13.41" y="181.87" pressure="0.91"/>
  </stroke>
  <stroke id="1126" atlas="0" sx="1767" sy="149" w="18" h="16" x="237" y="178" layer="0" colour="#1A1316" size="10.52">
    <point x="244.5" y="185.5" pressure="0.91"/>
    <point x="247.12" y="185.77" pressure="0.91"/>
  </stroke>
  <stroke id="1127" atlas="0" sx="1786" sy="149" w="18" h="16" x="9" y="217" layer="0" colour="#E3AE9A" size="10.52">
    <point x="19.5" y="225.5" pressure="0.91"/>
    <point x="16.9" y="225.11" pressure="0.91"/>
  </stroke>
  <stroke id="1128" atlas="0" sx="208" sy="76" w="15" h="18" x="271" y="43" layer="0" colour="#C4C1C1" size="10.52">
    <point x="278.5" y="53.5" pressure="0.91"/>
    <point x="278.55" y="50.87" pressure="0.91"/>
  </stroke>
  <stroke id="1129" atlas="0" sx="224" sy="76" w="15" h="18" x="243" y="131" layer="0" colour="#AAA8A8" size="10.52">
    <point x="250.5" y="141.5" pressure="0.91"/>
    <point x="250.6" y="138.87" pressure="0.91"/>
  </stroke>
  <stroke id="1130" atlas="0" sx="1656" sy="113" w="17" h="17" x="165" y="71" layer="0" colour="#4B3731" size="10.52">
    <point x="174.5" y="78.5" pressure="0.91"/>
    <point x="172.38" y="80.06" pressure="0.91"/>
  </stroke>
  <stroke id="1131" atlas="0" sx="2027" sy="113" w="14" h="17" x="0" y="68" layer="0" colour="#332B59" size="10.52">
    <point x="4.5" y="77.5" pressure="0.91"/>
    <point x="6.16" y="75.46" pressure="0.91"/>
  </stroke>
  <stroke id="1132" atlas="0" sx="1805" sy="149" w="18" h="16" x="142" y="153" layer="0" colour="#636365" size="10.52">
    <point x="152.5" y="161.5" pressure="0.91"/>
    <point x="149.88" y="161.26" pressure="0.91"/>
  </stroke>
  <stroke id="1133" atlas="0" sx="1824" sy="149" w="18" h="16" x="189" y="122" layer="0" colour="#FFF3F3" size="10.52">
    <point x="196.5" y="129.5" pressure="0.91"/>
    <point x="199.09" y="129.96" pressure="0.91"/>
  </stroke>
  <stroke id="1134" atlas="0" sx="1674" sy="113" w="17" h="17" x="219" y="48" layer="0" colour="#ADA29E" size="10.52">
    <point x="228.5" y="55.5" pressure="0.91"/>
    <point x="226.93" y="57.61" pressure="0.91"/>
  </stroke>
  <stroke id="1135" atlas="0" sx="680" sy="57" w="16" h="18" x="198" y="113" layer="0" colour="#E3DDDD" size="10.52">
    <point x="205.5" y="123.5" pressure="0.91"/>
    <point x="206.2" y="120.96" pressure="0.91"/>
  </stroke>
  <stroke id="1136" atlas="0" sx="1902" sy="76" w="18" h="17" x="134" y="175" layer="0" colour="#150C0B" size="10.52">
    <point x="144.5" y="182.5" pressure="0.91"/>
    <point x="142.3" y="183.94" pressure="0.91"/>
  </stroke>
  <stroke id="1137" atlas="0" sx="1843" sy="149" w="18" h="16" x="77" y="10" layer="0" colour="#CDC2BC" size="10.52">
    <point x="87.5" y="17.5" pressure="0.91"/>
    <point x="85.07" y="18.51" pressure="0.91"/>
  </stroke>
  <stroke id="1138" atlas="0" sx="697" sy="57" w="16" h="18" x="289" y="26" layer="0" colour="#CFCCCD" size="10.52">
    <point x="297.5" y="36.5" pressure="0.91"/>
    <point x="296.64" y="34.02" pressure="0.91"/>
  </stroke>
  <stroke id="1139" atlas="0" sx="714" sy="57" w="16" h="18" x="119" y="134" layer="0" colour="#2E1F17" size="10.52">
    <point x="127.5" y="141.5" pressure="0.91"/>
    <point x="126.86" y="144.05" pressure="0.91"/>
  </stroke>
  <stroke id="1140" atlas="0" sx="1722" sy="166" w="18" h="15" x="271" y="182" layer="0" colour="#000000" size="10.52">
    <point x="278.5" y="189.5" pressure="0.91"/>
    <point x="281.13" y="189.5" pressure="0.91"/>
  </stroke>
  <stroke id="1141" atlas="0" sx="1921" sy="76" w="18" h="17" x="85" y="154" layer="0" colour="#6E3925" size="10.52">
    <point x="95.5" y="163.5" pressure="0.91"/>
    <point x="93.31" y="162.04" pressure="0.91"/>
  </stroke>
  <stroke id="1142" atlas="0" sx="731" sy="57" w="16" h="18" x="39" y="128" layer="0" colour="#7D0F10" size="10.52">
    <point x="46.5" y="135.5" pressure="0.91"/>
    <point x="47.08" y="138.07" pressure="0.91"/>
  </stroke>
  <stroke id="1143" atlas="0" sx="748" sy="57" w="16" h="18" x="290" y="115" layer="0" colour="#B7B3A5" size="10.52">
    <point x="298.5" y="125.5" pressure="0.91"/>
    <point x="297.71" y="122.99" pressure="0.91"/>
  </stroke>
  <stroke id="1144" atlas="0" sx="1692" sy="113" w="17" h="17" x="200" y="157" layer="0" colour="#B6423F" size="10.52">
    <point x="207.5" y="166.5" pressure="0.91"/>
    <point x="209.49" y="164.78" pressure="0.91"/>
  </stroke>
  <stroke id="1145" atlas="0" sx="765" sy="57" w="16" h="18" x="215" y="147" layer="0" colour="#B5B1B3" size="10.52">
    <point x="222.5" y="157.5" pressure="0.91"/>
    <point x="223.65" y="155.13" pressure="0.91"/>
  </stroke>
  <stroke id="1146" atlas="0" sx="1862" sy="149" w="18" h="16" x="284" y="165" layer="0" colour="#6F6965" size="10.52">
    <point x="291.5" y="173.5" pressure="0.91"/>
    <point x="293.94" y="172.53" pressure="0.91"/>
  </stroke>
  <stroke id="1147" atlas="0" sx="1881" sy="149" w="18" h="16" x="114" y="57" layer="0" colour="#997E6F" size="10.52">
    <point x="124.5" y="65.5" pressure="0.91"/>
    <point x="122.0" y="64.69" pressure="0.91"/>
  </stroke>
  <stroke id="1148" atlas="0" sx="782" sy="57" w="16" h="18" x="4" y="107" layer="0" colour="#C0B4AE" size="10.52">
    <point x="11.5" y="117.5" pressure="0.91"/>
    <point x="11.76" y="114.88" pressure="0.91"/>
  </stroke>
  <stroke id="1149" atlas="0" sx="1900" sy="149" w="18" h="16" x="209" y="88" layer="0" colour="#D3C9BE" size="10.52">
    <point x="216.5" y="96.5" pressure="0.91"/>
    <point x="218.87" y="95.37" pressure="0.91"/>
  </stroke>
  <stroke id="1150" atlas="0" sx="1919" sy="149" w="18" h="16" x="119" y="167" layer="0" colour="#100A07" size="10.52">
    <point x="129.5" y="175.5" pressure="0.91"/>
    <point x="126.91" y="175.05" pressure="0.91"/>
  </stroke>
  <stroke id="1151" atlas="0" sx="1710" sy="113" w="17" h="17" x="285" y="8" layer="0" colour="#CDC4BE" size="10.52">
    <point x="294.5" y="17.5" pressure="0.91"/>
    <point x="292.69" y="15.59" pressure="0.91"/>
  </stroke>
  <stroke id="1152" atlas="0" sx="1938" sy="149" w="18" h="16" x="120" y="174" layer="0" colour="#591723" size="10.52">
    <point x="130.5" y="182.5" pressure="0.91"/>
    <point x="127.93" y="181.94" pressure="0.91"/>
  </stroke>
  <stroke id="1153" atlas="0" sx="1957" sy="149" w="18" h="16" x="187" y="213" layer="0" colour="#8D7296" size="10.52">
    <point x="197.5" y="221.5" pressure="0.91"/>
    <point x="195.0" y="220.7" pressure="0.91"/>
  </stroke>
  <stroke id="1154" atlas="0" sx="1728" sy="113" w="17" h="17" x="267" y="118" layer="0" colour="#858688" size="10.52">
    <point x="276.5" y="127.5" pressure="0.91"/>
    <point x="274.88" y="125.43" pressure="0.91"/>
  </stroke>
  <stroke id="1155" atlas="0" sx="367" sy="76" w="14" h="18" x="0" y="95" layer="0" colour="#BDB3BA" size="10.52">
    <point x="6.5" y="105.5" pressure="0.91"/>
    <point x="6.25" y="102.88" pressure="0.91"/>
  </stroke>
  <stroke id="1156" atlas="0" sx="1741" sy="166" w="18" h="15" x="253" y="225" layer="0" colour="#1F1C13" size="10.52">
    <point x="260.5" y="232.5" pressure="0.91"/>
    <point x="262.98" y="233.36" pressure="0.91"/>
  </stroke>
  <stroke id="1157" atlas="0" sx="309" sy="183" w="16" h="13" x="77" y="0" layer="0" colour="#CBC3BC" size="10.52">
    <point x="85.5" y="2.5" pressure="0.91"/>
    <point x="84.62" y="4.98" pressure="0.91"/>
  </stroke>
  <stroke id="1158" atlas="0" sx="1940" sy="76" w="18" h="17" x="152" y="198" layer="0" colour="#BD6962" size="10.52">
    <point x="162.5" y="207.5" pressure="0.91"/>
    <point x="160.16" y="206.3" pressure="0.91"/>
  </stroke>
  <stroke id="1159" atlas="0" sx="1976" sy="149" w="18" h="16" x="217" y="210" layer="0" colour="#6C4A3E" size="10.52">
    <point x="227.5" y="218.5" pressure="0.91"/>
    <point x="225.05" y="217.55" pressure="0.91"/>
  </stroke>
  <stroke id="1160" atlas="0" sx="1995" sy="149" w="18" h="16" x="256" y="168" layer="0" colour="#000000" size="10.52">
    <point x="263.5" y="175.5" pressure="0.91"/>
    <point x="266.12" y="175.67" pressure="0.91"/>
  </stroke>
  <stroke id="1161" atlas="0" sx="799" sy="57" w="16" h="18" x="104" y="156" layer="0" colour="#000000" size="10.52">
    <point x="112.5" y="166.5" pressure="0.91"/>
    <point x="111.49" y="164.07" pressure="0.91"/>
  </stroke>
  <stroke id="1162" atlas="0" sx="816" sy="57" w="16" h="18" x="153" y="99" layer="0" colour="#97837F" size="10.52">
    <point x="160.5" y="106.5" pressure="0.91"/>
    <point x="160.92" y="109.1" pressure="0.91"/>
  </stroke>
  <stroke id="1163" atlas="0" sx="486" sy="166" w="10" h="16" x="0" y="21" layer="0" colour="#4E3071" size="10.52">
    <point x="2.5" y="28.5" pressure="0.91"/>
    <point x="0.0" y="28.97" pressure="0.91"/>
  </stroke>
  <stroke id="1164" atlas="0" sx="2014" sy="149" w="18" h="16" x="186" y="80" layer="0" colour="#C1B7B1" size="10.52">
    <point x="196.5" y="87.5" pressure="0.91"/>
    <point x="193.97" y="88.2" pressure="0.91"/>
  </stroke>
  <stroke id="1165" atlas="0" sx="1877" sy="166" w="13" h="15" x="307" y="216" layer="0" colour="#000000" size="10.52">
    <point x="314.5" y="223.5" pressure="0.91"/>
    <point x="317.13" y="223.5" pressure="0.91"/>
  </stroke>
  <stroke id="1166" atlas="0" sx="833" sy="57" w="16" h="18" x="187" y="100" layer="0" colour="#CBC0BD" size="10.52">
    <point x="195.5" y="110.5" pressure="0.91"/>
    <point x="194.81" y="107.96" pressure="0.91"/>
  </stroke>
  <stroke id="1167" atlas="0" sx="1827" sy="198" w="18" h="10" x="228" y="0" layer="0" colour="#D6C4C2" size="10.52">
    <point x="238.5" y="2.5" pressure="0.91"/>
    <point x="236.32" y="1.03" pressure="0.91"/>
  </stroke>
  <stroke id="1168" atlas="0" sx="451" sy="166" w="11" h="16" x="0" y="32" layer="0" colour="#B7AFB7" size="10.52">
    <point x="0.5" y="40.5" pressure="0.91"/>
    <point x="3.01" y="39.71" pressure="0.91"/>
  </stroke>
  <stroke id="1169" atlas="0" sx="240" sy="76" w="15" h="18" x="29" y="151" layer="0" colour="#C7A076" size="10.52">
    <point x="36.5" y="158.5" pressure="0.91"/>
    <point x="36.55" y="161.13" pressure="0.91"/>
  </stroke>
  <stroke id="1170" atlas="0" sx="382" sy="76" w="14" h="18" x="0" y="146" layer="0" colour="#7A0F19" size="10.52">
    <point x="4.5" y="153.5" pressure="0.91"/>
    <point x="5.89" y="155.73" pressure="0.91"/>
  </stroke>
  <stroke id="1171" atlas="0" sx="850" sy="57" w="16" h="18" x="10" y="84" layer="0" colour="#500A09" size="10.52">
    <point x="18.5" y="94.5" pressure="0.91"/>
    <point x="17.35" y="92.13" pressure="0.91"/>
  </stroke>
  <stroke id="1172" atlas="0" sx="867" sy="57" w="16" h="18" x="95" y="40" layer="0" colour="#6F6A33" size="10.52">
    <point x="102.5" y="47.5" pressure="0.91"/>
    <point x="103.48" y="49.94" pressure="0.91"/>
  </stroke>
  <stroke id="1173" atlas="0" sx="0" sy="166" w="18" h="16" x="99" y="66" layer="0" colour="#69583F" size="10.52">
    <point x="109.5" y="73.5" pressure="0.91"/>
    <point x="106.92" y="73.99" pressure="0.91"/>
  </stroke>
  <stroke id="1174" atlas="0" sx="1746" sy="113" w="17" h="17" x="94" y="122" layer="0" colour="#3A3A34" size="10.52">
    <point x="103.5" y="131.5" pressure="0.91"/>
    <point x="101.66" y="129.62" pressure="0.91"/>
  </stroke>
  <stroke id="1175" atlas="0" sx="19" sy="166" w="18" h="16" x="124" y="181" layer="0" colour="#9E3B2C" size="10.52">
    <point x="134.5" y="188.5" pressure="0.91"/>
    <point x="131.89" y="188.81" pressure="0.91"/>
  </stroke>
  <stroke id="1176" atlas="0" sx="38" sy="166" w="18" h="16" x="90" y="212" layer="0" colour="#9F5275" size="10.52">
    <point x="97.5" y="220.5" pressure="0.91"/>
    <point x="100.06" y="219.9" pressure="0.91"/>
  </stroke>
  <stroke id="1177" atlas="0" sx="1846" sy="198" w="18" h="10" x="248" y="230" layer="0" colour="#0F0704" size="10.52">
    <point x="255.5" y="238.5" pressure="0.91"/>
    <point x="258.1" y="238.14" pressure="0.91"/>
  </stroke>
  <stroke id="1178" atlas="0" sx="57" sy="166" w="18" h="16" x="268" y="176" layer="0" colour="#131313" size="10.52">
    <point x="275.5" y="184.5" pressure="0.91"/>
    <point x="278.1" y="184.07" pressure="0.91"/>
  </stroke>
  <stroke id="1179" atlas="0" sx="256" sy="76" w="15" h="18" x="157" y="123" layer="0" colour="#201C1B" size="10.52">
    <point x="164.5" y="130.5" pressure="0.91"/>
    <point x="164.63" y="133.13" pressure="0.91"/>
  </stroke>
  <stroke id="1180" atlas="0" sx="272" sy="76" w="15" h="18" x="247" y="93" layer="0" colour="#6F6D67" size="10.52">
    <point x="254.5" y="103.5" pressure="0.91"/>
    <point x="254.47" y="100.87" pressure="0.91"/>
  </stroke>
  <stroke id="1181" atlas="0" sx="1959" sy="76" w="18" h="17" x="277" y="129" layer="0" colour="#B2ADAB" size="10.52">
    <point x="284.5" y="136.5" pressure="0.91"/>
    <point x="286.83" y="137.72" pressure="0.91"/>
  </stroke>
  <stroke id="1182" atlas="0" sx="76" sy="166" w="18" h="16" x="129" y="2" layer="0" colour="#B7AB9D" size="10.52">
    <point x="136.5" y="10.5" pressure="0.91"/>
    <point x="139.07" y="9.96" pressure="0.91"/>
  </stroke>
  <stroke id="1183" atlas="0" sx="1764" sy="113" w="17" h="17" x="220" y="91" layer="0" colour="#C2B7AF" size="10.52">
    <point x="227.5" y="100.5" pressure="0.91"/>
    <point x="229.5" y="98.8" pressure="0.91"/>
  </stroke>
  <stroke id="1184" atlas="0" sx="1710" sy="0" w="17" h="18" x="149" y="189" layer="0" colour="#8B2826" size="10.52">
    <point x="158.5" y="196.5" pressure="0.91"/>
    <point x="157.25" y="198.81" pressure="0.91"/>
  </stroke>
  <stroke id="1185" atlas="0" sx="1782" sy="113" w="17" h="17" x="40" y="154" layer="0" colour="#FF6F50" size="10.52">
    <point x="47.5" y="163.5" pressure="0.91"/>
    <point x="49.29" y="161.58" pressure="0.91"/>
  </stroke>
  <stroke id="1186" atlas="0" sx="884" sy="57" w="16" h="18" x="107" y="131" layer="0" colour="#100C0D" size="10.52">
    <point x="115.5" y="141.5" pressure="0.91"/>
    <point x="115.18" y="138.89" pressure="0.91"/>
  </stroke>
  <stroke id="1187" atlas="0" sx="1978" sy="76" w="18" h="17" x="258" y="15" layer="0" colour="#4F3D09" size="10.52">
    <point x="268.5" y="24.5" pressure="0.91"/>
    <point x="266.3" y="23.05" pressure="0.91"/>
  </stroke>
  <stroke id="1188" atlas="0" sx="1883" sy="198" w="17" h="10" x="262" y="230" layer="0" colour="#2C301C" size="10.52">
    <point x="269.5" y="237.5" pressure="0.91"/>
    <point x="271.59" y="239.1" pressure="0.91"/>
  </stroke>
  <stroke id="1189" atlas="0" sx="901" sy="57" w="16" h="18" x="20" y="28" layer="0" colour="#5E546A" size="10.52">
    <point x="28.5" y="38.5" pressure="0.91"/>
    <point x="27.96" y="35.93" pressure="0.91"/>
  </stroke>
  <stroke id="1190" atlas="0" sx="206" sy="183" w="17" h="13" x="217" y="0" layer="0" colour="#D8CECB" size="10.52">
    <point x="226.5" y="5.5" pressure="0.91"/>
    <point x="225.02" y="3.33" pressure="0.91"/>
  </stroke>
  <stroke id="1191" atlas="0" sx="918" sy="57" w="16" h="18" x="24" y="16" layer="0" colour="#5F515F" size="10.52">
    <point x="31.5" y="23.5" pressure="0.91"/>
    <point x="32.19" y="26.04" pressure="0.91"/>
  </stroke>
  <stroke id="1192" atlas="0" sx="95" sy="166" w="18" h="16" x="251" y="202" layer="0" colour="#28231B" size="10.52">
    <point x="261.5" y="210.5" pressure="0.91"/>
    <point x="258.92" y="209.97" pressure="0.91"/>
  </stroke>
  <stroke id="1193" atlas="0" sx="114" sy="166" w="18" h="16" x="201" y="73" layer="0" colour="#C0AFAD" size="10.52">
    <point x="211.5" y="81.5" pressure="0.91"/>
    <point x="208.88" y="81.29" pressure="0.91"/>
  </stroke>
  <stroke id="1194" atlas="0" sx="1800" sy="113" w="17" h="17" x="227" y="199" layer="0" colour="#000000" size="10.52">
    <point x="236.5" y="208.5" pressure="0.91"/>
    <point x="234.49" y="206.8" pressure="0.91"/>
  </stroke>
  <stroke id="1195" atlas="0" sx="1818" sy="113" w="17" h="17" x="261" y="125" layer="0" colour="#A1A0A7" size="10.52">
    <point x="268.5" y="132.5" pressure="0.91"/>
    <point x="270.58" y="134.12" pressure="0.91"/>
  </stroke>
  <stroke id="1196" atlas="0" sx="163" sy="198" w="17" h="11" x="176" y="229" layer="0" colour="#79180B" size="10.52">
    <point x="183.5" y="239.5" pressure="0.91"/>
    <point x="184.91" y="237.28" pressure="0.91"/>
  </stroke>
  <stroke id="1197" atlas="0" sx="1836" sy="113" w="17" h="17" x="131" y="27" layer="0" colour="#A18C61" size="10.52">
    <point x="138.5" y="34.5" pressure="0.91"/>
    <point x="140.36" y="36.36" pressure="0.91"/>
  </stroke>
  <stroke id="1198" atlas="0" sx="1854" sy="113" w="17" h="17" x="86" y="180" layer="0" colour="#FA6345" size="10.52">
    <point x="95.5" y="189.5" pressure="0.91"/>
    <point x="93.96" y="187.37" pressure="0.91"/>
  </stroke>
  <stroke id="1199" atlas="0" sx="133" sy="166" w="18" h="16" x="182" y="108" layer="0" colour="#F3E7E5" size="10.52">
    <point x="192.5" y="115.5" pressure="0.91"/>
    <point x="189.96" y="116.19" pressure="0.91"/>
  </stroke>
  <stroke id="1200" atlas="0" sx="1997" sy="76" w="18" h="17" x="21" y="159" layer="0" colour="#CDA7A3" size="10.52">
    <point x="28.5" y="166.5" pressure="0.91"/>
    <point x="30.7" y="167.93" pressure="0.91"/>
  </stroke>
  <stroke id="1201" atlas="0" sx="1728" sy="0" w="17" h="18" x="14" y="100" layer="0" colour="#8C342F" size="10.52">
    <point x="23.5" y="110.5" pressure="0.91"/>
    <point x="22.08" y="108.29" pressure="0.91"/>
  </stroke>
  <stroke id="1202" atlas="0" sx="935" sy="57" w="16" h="18" x="90" y="35" layer="0" colour="#94915A" size="10.52">
    <point x="97.5" y="45.5" pressure="0.91"/>
    <point x="97.79" y="42.89" pressure="0.91"/>
  </stroke>
  <stroke id="1203" atlas="0" sx="152" sy="166" w="18" h="16" x="247" y="10" layer="0" colour="#AD9F4B" size="10.52">
    <point x="257.5" y="18.5" pressure="0.91"/>
    <point x="254.92" y="17.99" pressure="0.91"/>
  </stroke>
  <stroke id="1204" atlas="0" sx="288" sy="76" w="15" h="18" x="265" y="89" layer="0" colour="#8F856E" size="10.52">
    <point x="272.5" y="96.5" pressure="0.91"/>
    <point x="272.61" y="99.13" pressure="0.91"/>
  </stroke>
  <stroke id="1205" atlas="0" sx="1891" sy="166" w="12" h="15" x="0" y="0" layer="0" colour="#C7BDC2" size="10.52">
    <point x="3.5" y="7.5" pressure="0.91"/>
    <point x="4.3" y="4.99" pressure="0.91"/>
  </stroke>
  <stroke id="1206" atlas="0" sx="1746" sy="0" w="17" h="18" x="214" y="21" layer="0" colour="#C5C0B3" size="10.52">
    <point x="221.5" y="28.5" pressure="0.91"/>
    <point x="222.67" y="30.85" pressure="0.91"/>
  </stroke>
  <stroke id="1207" atlas="0" sx="304" sy="76" w="15" h="18" x="203" y="126" layer="0" colour="#D7D6D9" size="10.52">
    <point x="210.5" y="136.5" pressure="0.91"/>
    <point x="210.38" y="133.87" pressure="0.91"/>
  </stroke>
  <stroke id="1208" atlas="0" sx="463" sy="166" w="11" h="16" x="0" y="125" layer="0" colour="#B6A4AC" size="10.52">
    <point x="0.5" y="132.5" pressure="0.91"/>
    <point x="3.11" y="132.83" pressure="0.91"/>
  </stroke>
  <stroke id="1209" atlas="0" sx="1872" sy="113" w="17" h="17" x="225" y="17" layer="0" colour="#DED4D0" size="10.52">
    <point x="232.5" y="24.5" pressure="0.91"/>
    <point x="234.42" y="26.3" pressure="0.91"/>
  </stroke>
  <stroke id="1210" atlas="0" sx="1890" sy="113" w="17" h="17" x="221" y="104" layer="0" colour="#C8BDB7" size="10.52">
    <point x="230.5" y="111.5" pressure="0.91"/>
    <point x="228.85" y="113.54" pressure="0.91"/>
  </stroke>
  <stroke id="1211" atlas="0" sx="245" sy="166" w="17" h="16" x="112" y="0" layer="0" colour="#CCC4BE" size="10.52">
    <point x="119.5" y="8.5" pressure="0.91"/>
    <point x="121.56" y="6.87" pressure="0.91"/>
  </stroke>
  <stroke id="1212" atlas="0" sx="97" sy="183" w="18" h="13" x="63" y="227" layer="0" colour="#C7522B" size="10.52">
    <point x="70.5" y="235.5" pressure="0.91"/>
    <point x="73.0" y="234.69" pressure="0.91"/>
  </stroke>
  <stroke id="1213" atlas="0" sx="1764" sy="0" w="17" h="18" x="251" y="150" layer="0" colour="#1D1C1A" size="10.52">
    <point x="260.5" y="160.5" pressure="0.91"/>
    <point x="259.08" y="158.28" pressure="0.91"/>
  </stroke>
  <stroke id="1214" atlas="0" sx="952" sy="57" w="16" h="18" x="200" y="204" layer="0" colour="#C63737" size="10.52">
    <point x="207.5" y="214.5" pressure="0.91"/>
    <point x="207.79" y="211.89" pressure="0.91"/>
  </stroke>
  <stroke id="1215" atlas="0" sx="2016" sy="76" w="18" h="17" x="133" y="164" layer="0" colour="#28191A" size="10.52">
    <point x="140.5" y="171.5" pressure="0.91"/>
    <point x="142.82" y="172.73" pressure="0.91"/>
  </stroke>
  <stroke id="1216" atlas="0" sx="1760" sy="166" w="18" h="15" x="300" y="168" layer="0" colour="#211B1C" size="10.52">
    <point x="307.5" y="175.5" pressure="0.91"/>
    <point x="310.13" y="175.52" pressure="0.91"/>
  </stroke>
  <stroke id="1217" atlas="0" sx="969" sy="57" w="16" h="18" x="181" y="136" layer="0" colour="#A59599" size="10.52">
    <point x="188.5" y="143.5" pressure="0.91"/>
    <point x="189.41" y="145.97" pressure="0.91"/>
  </stroke>
  <stroke id="1218" atlas="0" sx="0" sy="95" w="18" h="17" x="75" y="18" layer="0" colour="#CCBEBB" size="10.52">
    <point x="82.5" y="25.5" pressure="0.91"/>
    <point x="84.8" y="26.77" pressure="0.91"/>
  </stroke>
  <stroke id="1219" atlas="0" sx="1782" sy="0" w="17" h="18" x="113" y="103" layer="0" colour="#E0B8A7" size="10.52">
    <point x="120.5" y="110.5" pressure="0.91"/>
    <point x="121.8" y="112.79" pressure="0.91"/>
  </stroke>
  <stroke id="1220" atlas="0" sx="1800" sy="0" w="17" h="18" x="188" y="193" layer="0" colour="#D34F37" size="10.52">
    <point x="195.5" y="203.5" pressure="0.91"/>
    <point x="196.86" y="201.25" pressure="0.91"/>
  </stroke>
  <stroke id="1221" atlas="0" sx="619" sy="76" w="9" h="18" x="311" y="87" layer="0" colour="#D0CDC7" size="10.52">
    <point x="319.5" y="97.5" pressure="0.91"/>
    <point x="318.82" y="94.96" pressure="0.91"/>
  </stroke>
  <stroke id="1222" atlas="0" sx="171" sy="166" w="18" h="16" x="37" y="200" layer="0" colour="#FFAA55" size="10.52">
    <point x="47.5" y="208.5" pressure="0.91"/>
    <point x="44.88" y="208.24" pressure="0.91"/>
  </stroke>
  <stroke id="1223" atlas="0" sx="1908" sy="113" w="17" h="17" x="264" y="133" layer="0" colour="#9C999F" size="10.52">
    <point x="271.5" y="140.5" pressure="0.91"/>
    <point x="273.57" y="142.12" pressure="0.91"/>
  </stroke>
  <stroke id="1224" atlas="0" sx="190" sy="166" w="18" h="16" x="69" y="127" layer="0" colour="#5A4940" size="10.52">
    <point x="79.5" y="134.5" pressure="0.91"/>
    <point x="76.96" y="135.19" pressure="0.91"/>
  </stroke>
  <stroke id="1225" atlas="0" sx="320" sy="76" w="15" h="18" x="270" y="37" layer="0" colour="#E5E2E3" size="10.52">
    <point x="277.5" y="47.5" pressure="0.91"/>
    <point x="277.61" y="44.87" pressure="0.91"/>
  </stroke>
  <stroke id="1226" atlas="0" sx="1818" sy="0" w="17" h="18" x="236" y="134" layer="0" colour="#8F8C8C" size="10.52">
    <point x="243.5" y="141.5" pressure="0.91"/>
    <point x="244.83" y="143.77" pressure="0.91"/>
  </stroke>
  <stroke id="1227" atlas="0" sx="1926" sy="113" w="17" h="17" x="255" y="58" layer="0" colour="#5F4B05" size="10.52">
    <point x="262.5" y="65.5" pressure="0.91"/>
    <point x="264.13" y="67.57" pressure="0.91"/>
  </stroke>
  <stroke id="1228" atlas="0" sx="336" sy="76" w="15" h="18" x="124" y="81" layer="0" colour="#D8A49B" size="10.52">
    <point x="131.5" y="88.5" pressure="0.91"/>
    <point x="131.34" y="91.13" pressure="0.91"/>
  </stroke>
  <stroke id="1229" atlas="0" sx="1944" sy="113" w="17" h="17" x="295" y="46" layer="0" colour="#969697" size="10.52">
    <point x="304.5" y="55.5" pressure="0.91"/>
    <point x="302.69" y="53.59" pressure="0.91"/>
  </stroke>
  <stroke id="1230" atlas="0" sx="986" sy="57" w="16" h="18" x="246" y="55" layer="0" colour="#292321" size="10.52">
    <point x="254.5" y="65.5" pressure="0.91"/>
    <point x="253.68" y="63.0" pressure="0.91"/>
  </stroke>
  <stroke id="1231" atlas="0" sx="1003" sy="57" w="16" h="18" x="114" y="179" layer="0" colour="#BD7D2D" size="10.52">
    <point x="122.5" y="189.5" pressure="0.91"/>
    <point x="122.26" y="186.88" pressure="0.91"/>
  </stroke>
  <stroke id="1232" atlas="0" sx="522" sy="183" w="11" h="12" x="83" y="181" layer="1" colour="#ED894B" size="5.26">
    <point x="88.5" y="186.5" pressure="0.91"/>
    <point x="88.44" y="187.81" pressure="0.91"/>
  </stroke>
  <stroke id="1233" atlas="0" sx="332" sy="198" w="12" h="11" x="171" y="162" layer="1" colour="#553C3F" size="5.26">
    <point x="176.5" y="167.5" pressure="0.91"/>
    <point x="177.62" y="166.81" pressure="0.91"/>
  </stroke>
  <stroke id="1234" atlas="0" sx="291" sy="211" w="11" h="7" x="38" y="0" layer="1" colour="#C2BFC1" size="5.26">
    <point x="43.5" y="0.5" pressure="0.91"/>
    <point x="43.18" y="1.78" pressure="0.91"/>
  </stroke>
  <stroke id="1235" atlas="0" sx="534" sy="183" w="11" h="12" x="217" y="190" layer="1" colour="#E08468" size="5.26">
    <point x="222.5" y="195.5" pressure="0.91"/>
    <point x="222.31" y="196.8" pressure="0.91"/>
  </stroke>
  <stroke id="1236" atlas="0" sx="546" sy="183" w="11" h="12" x="298" y="92" layer="1" colour="#C4BCB7" size="5.26">
    <point x="303.5" y="98.5" pressure="0.91"/>
    <point x="302.77" y="97.41" pressure="0.91"/>
  </stroke>
  <stroke id="1237" atlas="0" sx="345" sy="198" w="12" h="11" x="87" y="15" layer="1" colour="#BDB8AF" size="5.26">
    <point x="93.5" y="20.5" pressure="0.91"/>
    <point x="92.45" y="21.29" pressure="0.91"/>
  </stroke>
  <stroke id="1238" atlas="0" sx="358" sy="198" w="12" h="11" x="160" y="193" layer="1" colour="#D45543" size="5.26">
    <point x="166.5" y="198.5" pressure="0.91"/>
    <point x="165.2" y="198.68" pressure="0.91"/>
  </stroke>
  <stroke id="1239" atlas="0" sx="371" sy="198" w="12" h="11" x="307" y="108" layer="1" colour="#E1D7D1" size="5.26">
    <point x="312.5" y="113.5" pressure="0.91"/>
    <point x="313.81" y="113.63" pressure="0.91"/>
  </stroke>
  <stroke id="1240" atlas="0" sx="558" sy="183" w="11" h="12" x="145" y="136" layer="1" colour="#000000" size="5.26">
    <point x="150.5" y="142.5" pressure="0.91"/>
    <point x="150.32" y="141.2" pressure="0.91"/>
  </stroke>
  <stroke id="1241" atlas="0" sx="570" sy="183" w="11" h="12" x="173" y="68" layer="1" colour="#3B2A15" size="5.26">
    <point x="178.5" y="73.5" pressure="0.91"/>
    <point x="177.87" y="74.65" pressure="0.91"/>
  </stroke>
  <stroke id="1242" atlas="0" sx="384" sy="198" w="12" h="11" x="176" y="150" layer="1" colour="#ADA1A0" size="5.26">
    <point x="181.5" y="155.5" pressure="0.91"/>
    <point x="182.81" y="155.55" pressure="0.91"/>
  </stroke>
  <stroke id="1243" atlas="0" sx="582" sy="183" w="11" h="12" x="110" y="182" layer="1" colour="#D03B3D" size="5.26">
    <point x="115.5" y="188.5" pressure="0.91"/>
    <point x="116.25" y="187.42" pressure="0.91"/>
  </stroke>
  <stroke id="1244" atlas="0" sx="397" sy="198" w="12" h="11" x="275" y="118" layer="1" colour="#9A948E" size="5.26">
    <point x="280.5" y="123.5" pressure="0.91"/>
    <point x="281.78" y="123.81" pressure="0.91"/>
  </stroke>
  <stroke id="1245" atlas="0" sx="410" sy="198" w="12" h="11" x="292" y="163" layer="1" colour="#766E6D" size="5.26">
    <point x="297.5" y="168.5" pressure="0.91"/>
    <point x="298.81" y="168.48" pressure="0.91"/>
  </stroke>
  <stroke id="1246" atlas="0" sx="423" sy="198" w="12" h="11" x="192" y="65" layer="1" colour="#A89C96" size="5.26">
    <point x="198.5" y="70.5" pressure="0.91"/>
    <point x="197.19" y="70.6" pressure="0.91"/>
  </stroke>
  <stroke id="1247" atlas="0" sx="594" sy="183" w="11" h="12" x="247" y="36" layer="1" colour="#624F21" size="5.26">
    <point x="252.5" y="41.5" pressure="0.91"/>
    <point x="252.59" y="42.81" pressure="0.91"/>
  </stroke>
  <stroke id="1248" atlas="0" sx="606" sy="183" w="11" h="12" x="25" y="155" layer="1" colour="#CDAEB0" size="5.26">
    <point x="30.5" y="161.5" pressure="0.91"/>
    <point x="30.59" y="160.19" pressure="0.91"/>
  </stroke>
  <stroke id="1249" atlas="0" sx="618" sy="183" w="11" h="12" x="160" y="152" layer="1" colour="#544F56" size="5.26">
    <point x="165.5" y="157.5" pressure="0.91"/>
    <point x="166.28" y="158.56" pressure="0.91"/>
  </stroke>
  <stroke id="1250" atlas="0" sx="1541" sy="198" w="11" h="11" x="41" y="16" layer="1" colour="#C8C3BA" size="5.26">
    <point x="46.5" y="21.5" pressure="0.91"/>
    <point x="45.62" y="20.53" pressure="0.91"/>
  </stroke>
  <stroke id="1251" atlas="0" sx="255" sy="211" w="11" h="8" x="7" y="0" layer="1" colour="#000000" size="5.26">
    <point x="12.5" y="1.5" pressure="0.91"/>
    <point x="12.64" y="2.81" pressure="0.91"/>
  </stroke>
  <stroke id="1252" atlas="0" sx="630" sy="183" w="11" h="12" x="44" y="107" layer="1" colour="#570E12" size="5.26">
    <point x="49.5" y="112.5" pressure="0.91"/>
    <point x="50.22" y="113.6" pressure="0.91"/>
  </stroke>
  <stroke id="1253" atlas="0" sx="642" sy="183" w="11" h="12" x="196" y="79" layer="1" colour="#BFB7AD" size="5.26">
    <point x="201.5" y="84.5" pressure="0.91"/>
    <point x="202.26" y="85.58" pressure="0.91"/>
  </stroke>
  <stroke id="1254" atlas="0" sx="436" sy="198" w="12" h="11" x="254" y="103" layer="1" colour="#000000" size="5.26">
    <point x="260.5" y="108.5" pressure="0.91"/>
    <point x="259.44" y="109.27" pressure="0.91"/>
  </stroke>
  <stroke id="1255" atlas="0" sx="654" sy="183" w="11" h="12" x="235" y="121" layer="1" colour="#D3CFD7" size="5.26">
    <point x="240.5" y="127.5" pressure="0.91"/>
    <point x="240.97" y="126.27" pressure="0.91"/>
  </stroke>
  <stroke id="1256" atlas="0" sx="666" sy="183" w="11" h="12" x="254" y="17" layer="1" colour="#BCB192" size="5.26">
    <point x="259.5" y="23.5" pressure="0.91"/>
    <point x="259.74" y="22.21" pressure="0.91"/>
  </stroke>
  <stroke id="1257" atlas="0" sx="678" sy="183" w="11" h="12" x="30" y="128" layer="1" colour="#974B4F" size="5.26">
    <point x="35.5" y="134.5" pressure="0.91"/>
    <point x="34.74" y="133.43" pressure="0.91"/>
  </stroke>
  <stroke id="1258" atlas="0" sx="303" sy="211" w="11" h="7" x="134" y="233" layer="1" colour="#BB1E18" size="5.26">
    <point x="139.5" y="239.5" pressure="0.91"/>
    <point x="139.54" y="238.19" pressure="0.91"/>
  </stroke>
  <stroke id="1259" atlas="0" sx="449" sy="198" w="12" h="11" x="160" y="109" layer="1" colour="#595258" size="5.26">
    <point x="165.5" y="114.5" pressure="0.91"/>
    <point x="166.55" y="115.3" pressure="0.91"/>
  </stroke>
  <stroke id="1260" atlas="0" sx="690" sy="183" w="11" h="12" x="293" y="97" layer="1" colour="#C1B7B1" size="5.26">
    <point x="298.5" y="103.5" pressure="0.91"/>
    <point x="298.82" y="102.22" pressure="0.91"/>
  </stroke>
  <stroke id="1261" atlas="0" sx="702" sy="183" w="11" h="12" x="297" y="95" layer="1" colour="#BEBAAF" size="5.26">
    <point x="302.5" y="101.5" pressure="0.91"/>
    <point x="301.75" y="100.42" pressure="0.91"/>
  </stroke>
  <stroke id="1262" atlas="0" sx="714" sy="183" w="11" h="12" x="291" y="35" layer="1" colour="#959394" size="5.26">
    <point x="296.5" y="41.5" pressure="0.91"/>
    <point x="296.32" y="40.2" pressure="0.91"/>
  </stroke>
  <stroke id="1263" atlas="0" sx="726" sy="183" w="11" h="12" x="223" y="151" layer="1" colour="#E7DDE0" size="5.26">
    <point x="228.5" y="157.5" pressure="0.91"/>
    <point x="229.04" y="156.3" pressure="0.91"/>
  </stroke>
  <stroke id="1264" atlas="0" sx="738" sy="183" w="11" h="12" x="45" y="113" layer="1" colour="#6D100D" size="5.26">
    <point x="50.5" y="118.5" pressure="0.91"/>
    <point x="50.91" y="119.75" pressure="0.91"/>
  </stroke>
  <stroke id="1265" atlas="0" sx="750" sy="183" w="11" h="12" x="296" y="143" layer="1" colour="#A99D99" size="5.26">
    <point x="301.5" y="149.5" pressure="0.91"/>
    <point x="302.28" y="148.44" pressure="0.91"/>
  </stroke>
  <stroke id="1266" atlas="0" sx="399" sy="211" w="12" h="6" x="166" y="0" layer="1" colour="#C3BABC" size="5.26">
    <point x="171.5" y="0.5" pressure="0.91"/>
    <point x="172.81" y="0.65" pressure="0.91"/>
  </stroke>
  <stroke id="1267" atlas="0" sx="462" sy="198" w="12" h="11" x="233" y="168" layer="1" colour="#6E6258" size="5.26">
    <point x="238.5" y="173.5" pressure="0.91"/>
    <point x="239.81" y="173.58" pressure="0.91"/>
  </stroke>
  <stroke id="1268" atlas="0" sx="1553" sy="198" w="11" h="11" x="38" y="17" layer="1" colour="#CFBFBB" size="5.26">
    <point x="43.5" y="22.5" pressure="0.91"/>
    <point x="42.52" y="21.62" pressure="0.91"/>
  </stroke>
  <stroke id="1269" atlas="0" sx="762" sy="183" w="11" h="12" x="15" y="119" layer="1" colour="#C6B1AE" size="5.26">
    <point x="20.5" y="125.5" pressure="0.91"/>
    <point x="20.33" y="124.2" pressure="0.91"/>
  </stroke>
  <stroke id="1270" atlas="0" sx="475" sy="198" w="12" h="11" x="181" y="22" layer="1" colour="#DAD1CF" size="5.26">
    <point x="187.5" y="27.5" pressure="0.91"/>
    <point x="186.41" y="26.77" pressure="0.91"/>
  </stroke>
  <stroke id="1271" atlas="0" sx="488" sy="198" w="12" h="11" x="296" y="193" layer="1" colour="#030303" size="5.26">
    <point x="301.5" y="198.5" pressure="0.91"/>
    <point x="302.82" y="198.5" pressure="0.91"/>
  </stroke>
  <stroke id="1272" atlas="0" sx="774" sy="183" w="11" h="12" x="239" y="161" layer="1" colour="#B1A99E" size="5.26">
    <point x="244.5" y="167.5" pressure="0.91"/>
    <point x="245.07" y="166.31" pressure="0.91"/>
  </stroke>
  <stroke id="1273" atlas="0" sx="786" sy="183" w="11" h="12" x="156" y="120" layer="1" colour="#090909" size="5.26">
    <point x="161.5" y="125.5" pressure="0.91"/>
    <point x="160.94" y="126.69" pressure="0.91"/>
  </stroke>
  <stroke id="1274" atlas="0" sx="501" sy="198" w="12" h="11" x="166" y="31" layer="1" colour="#4E2D11" size="5.26">
    <point x="171.5" y="36.5" pressure="0.91"/>
    <point x="172.64" y="37.16" pressure="0.91"/>
  </stroke>
  <stroke id="1275" atlas="0" sx="514" sy="198" w="12" h="11" x="188" y="135" layer="1" colour="#FBEFEE" size="5.26">
    <point x="193.5" y="140.5" pressure="0.91"/>
    <point x="194.74" y="140.93" pressure="0.91"/>
  </stroke>
  <stroke id="1276" atlas="0" sx="1565" sy="198" w="11" h="11" x="246" y="48" layer="1" colour="#0F0D0B" size="5.26">
    <point x="251.5" y="53.5" pressure="0.91"/>
    <point x="250.54" y="52.6" pressure="0.91"/>
  </stroke>
  <stroke id="1277" atlas="0" sx="527" sy="198" w="12" h="11" x="38" y="188" layer="1" colour="#D5704B" size="5.26">
    <point x="44.5" y="193.5" pressure="0.91"/>
    <point x="43.22" y="193.19" pressure="0.91"/>
  </stroke>
  <stroke id="1278" atlas="0" sx="540" sy="198" w="12" h="11" x="158" y="44" layer="1" colour="#503310" size="5.26">
    <point x="163.5" y="49.5" pressure="0.91"/>
    <point x="164.79" y="49.75" pressure="0.91"/>
  </stroke>
  <stroke id="1279" atlas="0" sx="798" sy="183" w="11" h="12" x="207" y="187" layer="1" colour="#CB3622" size="5.26">
    <point x="212.5" y="192.5" pressure="0.91"/>
    <point x="212.82" y="193.78" pressure="0.91"/>
  </stroke>
  <stroke id="1280" atlas="0" sx="810" sy="183" w="11" h="12" x="133" y="60" layer="1" colour="#D4A9A1" size="5.26">
    <point x="138.5" y="65.5" pressure="0.91"/>
    <point x="138.72" y="66.8" pressure="0.91"/>
  </stroke>
  <stroke id="1281" atlas="0" sx="553" sy="198" w="12" h="11" x="10" y="210" layer="1" colour="#AD898F" size="5.26">
    <point x="16.5" y="215.5" pressure="0.91"/>
    <point x="15.37" y="216.17" pressure="0.91"/>
  </stroke>
  <stroke id="1282" atlas="0" sx="1577" sy="198" w="11" h="11" x="3" y="139" layer="1" colour="#DCA6B0" size="5.26">
    <point x="8.5" y="144.5" pressure="0.91"/>
    <point x="9.44" y="145.42" pressure="0.91"/>
  </stroke>
  <stroke id="1283" atlas="0" sx="566" sy="198" w="12" h="11" x="228" y="228" layer="1" colour="#43413A" size="5.26">
    <point x="233.5" y="233.5" pressure="0.91"/>
    <point x="234.81" y="233.35" pressure="0.91"/>
  </stroke>
  <stroke id="1284" atlas="0" sx="822" sy="183" w="11" h="12" x="21" y="59" layer="1" colour="#060209" size="5.26">
    <point x="26.5" y="64.5" pressure="0.91"/>
    <point x="25.94" y="65.69" pressure="0.91"/>
  </stroke>
  <stroke id="1285" atlas="0" sx="68" sy="198" w="6" h="12" x="0" y="152" layer="1" colour="#840F0F" size="5.26">
    <point x="0.5" y="157.5" pressure="0.91"/>
    <point x="0.46" y="158.81" pressure="0.91"/>
  </stroke>
  <stroke id="1286" atlas="0" sx="834" sy="183" w="11" h="12" x="76" y="123" layer="1" colour="#3F363C" size="5.26">
    <point x="81.5" y="128.5" pressure="0.91"/>
    <point x="82.07" y="129.69" pressure="0.91"/>
  </stroke>
  <stroke id="1287" atlas="0" sx="579" sy="198" w="12" h="11" x="294" y="111" layer="1" colour="#B9ACA9" size="5.26">
    <point x="299.5" y="116.5" pressure="0.91"/>
    <point x="300.59" y="115.76" pressure="0.91"/>
  </stroke>
  <stroke id="1288" atlas="0" sx="592" sy="198" w="12" h="11" x="277" y="174" layer="1" colour="#140F0D" size="5.26">
    <point x="282.5" y="179.5" pressure="0.91"/>
    <point x="283.81" y="179.39" pressure="0.91"/>
  </stroke>
  <stroke id="1289" atlas="0" sx="1589" sy="198" w="11" h="11" x="129" y="169" layer="1" colour="#000000" size="5.26">
    <point x="134.5" y="174.5" pressure="0.91"/>
    <point x="133.59" y="173.55" pressure="0.91"/>
  </stroke>
  <stroke id="1290" atlas="0" sx="846" sy="183" w="11" h="12" x="32" y="50" layer="1" colour="#4F315B" size="5.26">
    <point x="37.5" y="55.5" pressure="0.91"/>
    <point x="36.87" y="56.66" pressure="0.91"/>
  </stroke>
  <stroke id="1291" atlas="0" sx="858" sy="183" w="11" h="12" x="10" y="39" layer="1" colour="#04020B" size="5.26">
    <point x="15.5" y="45.5" pressure="0.91"/>
    <point x="15.57" y="44.19" pressure="0.91"/>
  </stroke>
  <stroke id="1292" atlas="0" sx="870" sy="183" w="11" h="12" x="190" y="44" layer="1" colour="#EFE3E2" size="5.26">
    <point x="195.5" y="50.5" pressure="0.91"/>
    <point x="195.8" y="49.22" pressure="0.91"/>
  </stroke>
  <stroke id="1293" atlas="0" sx="882" sy="183" w="11" h="12" x="159" y="93" layer="1" colour="#C4BBB5" size="5.26">
    <point x="164.5" y="98.5" pressure="0.91"/>
    <point x="163.81" y="99.62" pressure="0.91"/>
  </stroke>
  <stroke id="1294" atlas="0" sx="605" sy="198" w="12" h="11" x="220" y="45" layer="1" colour="#CBBBB8" size="5.26">
    <point x="225.5" y="50.5" pressure="0.91"/>
    <point x="226.49" y="51.36" pressure="0.91"/>
  </stroke>
  <stroke id="1295" atlas="0" sx="618" sy="198" w="12" h="11" x="104" y="73" layer="1" colour="#DEB7AD" size="5.26">
    <point x="110.5" y="78.5" pressure="0.91"/>
    <point x="109.22" y="78.18" pressure="0.91"/>
  </stroke>
  <stroke id="1296" atlas="0" sx="631" sy="198" w="12" h="11" x="123" y="77" layer="1" colour="#FDCDB2" size="5.26">
    <point x="129.5" y="82.5" pressure="0.91"/>
    <point x="128.41" y="83.23" pressure="0.91"/>
  </stroke>
  <stroke id="1297" atlas="0" sx="894" sy="183" w="11" h="12" x="211" y="24" layer="1" colour="#DCD3C8" size="5.26">
    <point x="216.5" y="30.5" pressure="0.91"/>
    <point x="216.54" y="29.19" pressure="0.91"/>
  </stroke>
  <stroke id="1298" atlas="0" sx="644" sy="198" w="12" h="11" x="123" y="120" layer="1" colour="#000000" size="5.26">
    <point x="128.5" y="125.5" pressure="0.91"/>
    <point x="129.81" y="125.64" pressure="0.91"/>
  </stroke>
  <stroke id="1299" atlas="0" sx="657" sy="198" w="12" h="11" x="164" y="128" layer="1" colour="#000000" size="5.26">
    <point x="170.5" y="133.5" pressure="0.91"/>
    <point x="169.2" y="133.28" pressure="0.91"/>
  </stroke>
  <stroke id="1300" atlas="0" sx="906" sy="183" w="11" h="12" x="14" y="176" layer="1" colour="#710A37" size="5.26">
    <point x="19.5" y="181.5" pressure="0.91"/>
    <point x="19.43" y="182.81" pressure="0.91"/>
  </stroke>
  <stroke id="1301" atlas="0" sx="918" sy="183" w="11" h="12" x="36" y="19" layer="1" colour="#D7C8C1" size="5.26">
    <point x="41.5" y="25.5" pressure="0.91"/>
    <point x="41.14" y="24.23" pressure="0.91"/>
  </stroke>
  <stroke id="1302" atlas="0" sx="670" sy="198" w="12" h="11" x="116" y="8" layer="1" colour="#B3ADA5" size="5.26">
    <point x="121.5" y="13.5" pressure="0.91"/>
    <point x="122.57" y="12.73" pressure="0.91"/>
  </stroke>
  <stroke id="1303" atlas="0" sx="930" sy="183" w="11" h="12" x="85" y="128" layer="1" colour="#A69A99" size="5.26">
    <point x="90.5" y="133.5" pressure="0.91"/>
    <point x="91.22" y="134.6" pressure="0.91"/>
  </stroke>
  <stroke id="1304" atlas="0" sx="942" sy="183" w="11" h="12" x="93" y="53" layer="1" colour="#67442F" size="5.26">
    <point x="98.5" y="59.5" pressure="0.91"/>
    <point x="98.56" y="58.19" pressure="0.91"/>
  </stroke>
  <stroke id="1305" atlas="0" sx="954" sy="183" w="11" h="12" x="140" y="200" layer="1" colour="#EA9B46" size="5.26">
    <point x="145.5" y="206.5" pressure="0.91"/>
    <point x="145.1" y="205.25" pressure="0.91"/>
  </stroke>
  <stroke id="1306" atlas="0" sx="683" sy="198" w="12" h="11" x="37" y="32" layer="1" colour="#B8AAA5" size="5.26">
    <point x="42.5" y="37.5" pressure="0.91"/>
    <point x="43.8" y="37.69" pressure="0.91"/>
  </stroke>
  <stroke id="1307" atlas="0" sx="696" sy="198" w="12" h="11" x="216" y="95" layer="1" colour="#EDD8D6" size="5.26">
    <point x="221.5" y="100.5" pressure="0.91"/>
    <point x="222.59" y="99.77" pressure="0.91"/>
  </stroke>
  <stroke id="1308" atlas="0" sx="966" sy="183" w="11" h="12" x="229" y="172" layer="1" colour="#2A190B" size="5.26">
    <point x="234.5" y="178.5" pressure="0.91"/>
    <point x="234.47" y="177.19" pressure="0.91"/>
  </stroke>
  <stroke id="1309" atlas="0" sx="709" sy="198" w="12" h="11" x="179" y="176" layer="1" colour="#C0130D" size="5.26">
    <point x="185.5" y="181.5" pressure="0.91"/>
    <point x="184.45" y="182.29" pressure="0.91"/>
  </stroke>
  <stroke id="1310" atlas="0" sx="978" sy="183" w="11" h="12" x="2" y="156" layer="1" colour="#A31913" size="5.26">
    <point x="7.5" y="161.5" pressure="0.91"/>
    <point x="7.74" y="162.79" pressure="0.91"/>
  </stroke>
  <stroke id="1311" atlas="0" sx="990" sy="183" w="11" h="12" x="96" y="108" layer="1" colour="#12100B" size="5.26">
    <point x="101.5" y="114.5" pressure="0.91"/>
    <point x="102.1" y="113.33" pressure="0.91"/>
  </stroke>
  <stroke id="1312" atlas="0" sx="1002" sy="183" w="11" h="12" x="122" y="225" layer="1" colour="#B24847" size="5.26">
    <point x="127.5" y="230.5" pressure="0.91"/>
    <point x="128.22" y="231.6" pressure="0.91"/>
  </stroke>
  <stroke id="1313" atlas="0" sx="722" sy="198" w="12" h="11" x="247" y="192" layer="1" colour="#000000" size="5.26">
    <point x="252.5" y="197.5" pressure="0.91"/>
    <point x="253.82" y="197.5" pressure="0.91"/>
  </stroke>
  <stroke id="1314" atlas="0" sx="735" sy="198" w="12" h="11" x="11" y="107" layer="1" colour="#9F8D8B" size="5.26">
    <point x="17.5" y="112.5" pressure="0.91"/>
    <point x="16.27" y="112.02" pressure="0.91"/>
  </stroke>
  <stroke id="1315" atlas="0" sx="1014" sy="183" w="11" h="12" x="28" y="130" layer="1" colour="#BD8F91" size="5.26">
    <point x="33.5" y="136.5" pressure="0.91"/>
    <point x="32.71" y="135.45" pressure="0.91"/>
  </stroke>
  <stroke id="1316" atlas="0" sx="1026" sy="183" w="11" h="12" x="148" y="136" layer="1" colour="#000000" size="5.26">
    <point x="153.5" y="142.5" pressure="0.91"/>
    <point x="153.06" y="141.26" pressure="0.91"/>
  </stroke>
  <stroke id="1317" atlas="0" sx="748" sy="198" w="12" h="11" x="215" y="68" layer="1" colour="#EADDD4" size="5.26">
    <point x="221.5" y="73.5" pressure="0.91"/>
    <point x="220.2" y="73.32" pressure="0.91"/>
  </stroke>
  <stroke id="1318" atlas="0" sx="1038" sy="183" w="11" h="12" x="102" y="47" layer="1" colour="#4C451C" size="5.26">
    <point x="107.5" y="53.5" pressure="0.91"/>
    <point x="108.32" y="52.48" pressure="0.91"/>
  </stroke>
  <stroke id="1319" atlas="0" sx="1601" sy="198" w="11" h="11" x="246" y="33" layer="1" colour="#A26B3F" size="5.26">
    <point x="251.5" y="38.5" pressure="0.91"/>
    <point x="252.42" y="39.44" pressure="0.91"/>
  </stroke>
  <stroke id="1320" atlas="0" sx="267" sy="211" w="11" h="8" x="131" y="232" layer="1" colour="#B16E33" size="5.26">
    <point x="136.5" y="238.5" pressure="0.91"/>
    <point x="136.73" y="237.21" pressure="0.91"/>
  </stroke>
  <stroke id="1321" atlas="0" sx="1050" sy="183" w="11" h="12" x="12" y="43" layer="1" colour="#150826" size="5.26">
    <point x="17.5" y="48.5" pressure="0.91"/>
    <point x="18.12" y="49.66" pressure="0.91"/>
  </stroke>
  <stroke id="1322" atlas="0" sx="1062" sy="183" w="11" h="12" x="259" y="54" layer="1" colour="#482D04" size="5.26">
    <point x="264.5" y="60.5" pressure="0.91"/>
    <point x="264.25" y="59.21" pressure="0.91"/>
  </stroke>
  <stroke id="1323" atlas="0" sx="1074" sy="183" w="11" h="12" x="277" y="36" layer="1" colour="#A9A4A1" size="5.26">
    <point x="282.5" y="42.5" pressure="0.91"/>
    <point x="282.12" y="41.24" pressure="0.91"/>
  </stroke>
  <stroke id="1324" atlas="0" sx="1086" sy="183" w="11" h="12" x="47" y="209" layer="1" colour="#FF8157" size="5.26">
    <point x="52.5" y="215.5" pressure="0.91"/>
    <point x="52.21" y="214.22" pressure="0.91"/>
  </stroke>
  <stroke id="1325" atlas="0" sx="1098" sy="183" w="11" h="12" x="156" y="75" layer="1" colour="#E6C79C" size="5.26">
    <point x="161.5" y="81.5" pressure="0.91"/>
    <point x="162.01" y="80.29" pressure="0.91"/>
  </stroke>
  <stroke id="1326" atlas="0" sx="1110" sy="183" w="11" h="12" x="66" y="131" layer="1" colour="#EB694A" size="5.26">
    <point x="71.5" y="137.5" pressure="0.91"/>
    <point x="70.89" y="136.33" pressure="0.91"/>
  </stroke>
  <stroke id="1327" atlas="0" sx="1122" sy="183" w="11" h="12" x="5" y="58" layer="1" colour="#30184C" size="5.26">
    <point x="10.5" y="63.5" pressure="0.91"/>
    <point x="10.27" y="64.8" pressure="0.91"/>
  </stroke>
  <stroke id="1328" atlas="0" sx="761" sy="198" w="12" h="11" x="157" y="196" layer="1" colour="#F89753" size="5.26">
    <point x="162.5" y="201.5" pressure="0.91"/>
    <point x="163.7" y="202.04" pressure="0.91"/>
  </stroke>
  <stroke id="1329" atlas="0" sx="774" sy="198" w="12" h="11" x="215" y="222" layer="1" colour="#281609" size="5.26">
    <point x="220.5" y="227.5" pressure="0.91"/>
    <point x="221.8" y="227.32" pressure="0.91"/>
  </stroke>
  <stroke id="1330" atlas="0" sx="787" sy="198" w="12" h="11" x="140" y="113" layer="1" colour="#4B3E35" size="5.26">
    <point x="145.5" y="118.5" pressure="0.91"/>
    <point x="146.81" y="118.51" pressure="0.91"/>
  </stroke>
  <stroke id="1331" atlas="0" sx="315" sy="211" w="11" h="7" x="75" y="0" layer="1" colour="#C5B8B4" size="5.26">
    <point x="80.5" y="0.5" pressure="0.91"/>
    <point x="79.84" y="1.64" pressure="0.91"/>
  </stroke>
  <stroke id="1332" atlas="0" sx="800" sy="198" w="12" h="11" x="79" y="46" layer="1" colour="#DBD3C7" size="5.26">
    <point x="85.5" y="51.5" pressure="0.91"/>
    <point x="84.32" y="50.91" pressure="0.91"/>
  </stroke>
  <stroke id="1333" atlas="0" sx="1134" sy="183" w="11" h="12" x="62" y="0" layer="1" colour="#B6B0AE" size="5.26">
    <point x="67.5" y="6.5" pressure="0.91"/>
    <point x="67.51" y="5.19" pressure="0.91"/>
  </stroke>
  <stroke id="1334" atlas="0" sx="1146" sy="183" w="11" h="12" x="1" y="106" layer="1" colour="#CCC2C6" size="5.26">
    <point x="6.5" y="112.5" pressure="0.91"/>
    <point x="6.52" y="111.19" pressure="0.91"/>
  </stroke>
  <stroke id="1335" atlas="0" sx="1775" sy="198" w="6" h="11" x="0" y="18" layer="1" colour="#211238" size="5.26">
    <point x="0.5" y="23.5" pressure="0.91"/>
    <point x="0.0" y="23.88" pressure="0.91"/>
  </stroke>
  <stroke id="1336" atlas="0" sx="1158" sy="183" w="11" h="12" x="211" y="228" layer="1" colour="#120A07" size="5.26">
    <point x="216.5" y="233.5" pressure="0.91"/>
    <point x="216.98" y="234.72" pressure="0.91"/>
  </stroke>
  <stroke id="1337" atlas="0" sx="813" sy="198" w="12" h="11" x="173" y="102" layer="1" colour="#F1E8E4" size="5.26">
    <point x="179.5" y="107.5" pressure="0.91"/>
    <point x="178.47" y="106.68" pressure="0.91"/>
  </stroke>
  <stroke id="1338" atlas="0" sx="826" sy="198" w="12" h="11" x="143" y="150" layer="1" colour="#464539" size="5.26">
    <point x="149.5" y="155.5" pressure="0.91"/>
    <point x="148.21" y="155.26" pressure="0.91"/>
  </stroke>
  <stroke id="1339" atlas="0" sx="1170" sy="183" w="11" h="12" x="26" y="76" layer="1" colour="#954B5D" size="5.26">
    <point x="31.5" y="81.5" pressure="0.91"/>
    <point x="32.25" y="82.58" pressure="0.91"/>
  </stroke>
  <stroke id="1340" atlas="0" sx="839" sy="198" w="12" h="11" x="169" y="9" layer="1" colour="#DDD2D2" size="5.26">
    <point x="175.5" y="14.5" pressure="0.91"/>
    <point x="174.22" y="14.8" pressure="0.91"/>
  </stroke>
  <stroke id="1341" atlas="0" sx="1182" sy="183" w="11" h="12" x="133" y="36" layer="1" colour="#956A53" size="5.26">
    <point x="138.5" y="41.5" pressure="0.91"/>
    <point x="138.55" y="42.81" pressure="0.91"/>
  </stroke>
  <stroke id="1342" atlas="0" sx="1194" sy="183" w="11" h="12" x="261" y="93" layer="1" colour="#0F0601" size="5.26">
    <point x="266.5" y="98.5" pressure="0.91"/>
    <point x="266.86" y="99.77" pressure="0.91"/>
  </stroke>
  <stroke id="1343" atlas="0" sx="852" sy="198" w="12" h="11" x="229" y="208" layer="1" colour="#000000" size="5.26">
    <point x="235.5" y="213.5" pressure="0.91"/>
    <point x="234.24" y="213.88" pressure="0.91"/>
  </stroke>
  <stroke id="1344" atlas="0" sx="1206" sy="183" w="11" h="12" x="78" y="177" layer="1" colour="#E17C3A" size="5.26">
    <point x="83.5" y="182.5" pressure="0.91"/>
    <point x="84.12" y="183.66" pressure="0.91"/>
  </stroke>
  <stroke id="1345" atlas="0" sx="1613" sy="198" w="11" h="11" x="39" y="7" layer="1" colour="#A7A3A4" size="5.26">
    <point x="44.5" y="12.5" pressure="0.91"/>
    <point x="43.54" y="13.39" pressure="0.91"/>
  </stroke>
  <stroke id="1346" atlas="0" sx="1218" sy="183" w="11" h="12" x="51" y="159" layer="1" colour="#E09755" size="5.26">
    <point x="56.5" y="164.5" pressure="0.91"/>
    <point x="57.35" y="165.5" pressure="0.91"/>
  </stroke>
  <stroke id="1347" atlas="0" sx="1230" sy="183" w="11" h="12" x="269" y="63" layer="1" colour="#CAC7C8" size="5.26">
    <point x="274.5" y="68.5" pressure="0.91"/>
    <point x="274.7" y="69.8" pressure="0.91"/>
  </stroke>
  <stroke id="1348" atlas="0" sx="1242" sy="183" w="11" h="12" x="266" y="4" layer="1" colour="#B2A099" size="5.26">
    <point x="271.5" y="9.5" pressure="0.91"/>
    <point x="271.94" y="10.74" pressure="0.91"/>
  </stroke>
  <stroke id="1349" atlas="0" sx="1254" sy="183" w="11" h="12" x="135" y="187" layer="1" colour="#C46A3E" size="5.26">
    <point x="140.5" y="193.5" pressure="0.91"/>
    <point x="140.51" y="192.19" pressure="0.91"/>
  </stroke>
  <stroke id="1350" atlas="0" sx="1625" sy="198" w="11" h="11" x="80" y="229" layer="1" colour="#A05279" size="5.26">
    <point x="85.5" y="234.5" pressure="0.91"/>
    <point x="86.24" y="235.58" pressure="0.91"/>
  </stroke>
  <stroke id="1351" atlas="0" sx="1266" sy="183" w="11" h="12" x="2" y="23" layer="1" colour="#231C46" size="5.26">
    <point x="7.5" y="29.5" pressure="0.91"/>
    <point x="6.89" y="28.34" pressure="0.91"/>
  </stroke>
  <stroke id="1352" atlas="0" sx="1782" sy="198" w="6" h="11" x="0" y="57" layer="1" colour="#525485" size="5.26">
    <point x="0.5" y="62.5" pressure="0.91"/>
    <point x="0.0" y="62.41" pressure="0.91"/>
  </stroke>
  <stroke id="1353" atlas="0" sx="1278" sy="183" w="11" h="12" x="91" y="31" layer="1" colour="#C6B0A5" size="5.26">
    <point x="96.5" y="37.5" pressure="0.91"/>
    <point x="97.14" y="36.35" pressure="0.91"/>
  </stroke>
  <stroke id="1354" atlas="0" sx="1290" sy="183" w="11" h="12" x="196" y="2" layer="1" colour="#AEA6A0" size="5.26">
    <point x="201.5" y="8.5" pressure="0.91"/>
    <point x="202.33" y="7.48" pressure="0.91"/>
  </stroke>
  <stroke id="1355" atlas="0" sx="1302" sy="183" w="11" h="12" x="79" y="196" layer="1" colour="#E2723B" size="5.26">
    <point x="84.5" y="202.5" pressure="0.91"/>
    <point x="84.36" y="201.19" pressure="0.91"/>
  </stroke>
  <stroke id="1356" atlas="0" sx="865" sy="198" w="12" h="11" x="201" y="222" layer="1" colour="#943137" size="5.26">
    <point x="206.5" y="227.5" pressure="0.91"/>
    <point x="207.66" y="226.88" pressure="0.91"/>
  </stroke>
  <stroke id="1357" atlas="0" sx="878" sy="198" w="12" h="11" x="244" y="28" layer="1" colour="#7A6924" size="5.26">
    <point x="250.5" y="33.5" pressure="0.91"/>
    <point x="249.35" y="34.13" pressure="0.91"/>
  </stroke>
  <stroke id="1358" atlas="0" sx="1314" sy="183" w="11" h="12" x="207" y="200" layer="1" colour="#9E5608" size="5.26">
    <point x="212.5" y="206.5" pressure="0.91"/>
    <point x="212.26" y="205.21" pressure="0.91"/>
  </stroke>
  <stroke id="1359" atlas="0" sx="891" sy="198" w="12" h="11" x="210" y="134" layer="1" colour="#C3C3C6" size="5.26">
    <point x="216.5" y="139.5" pressure="0.91"/>
    <point x="215.28" y="139.02" pressure="0.91"/>
  </stroke>
  <stroke id="1360" atlas="0" sx="904" sy="198" w="12" h="11" x="90" y="202" layer="1" colour="#EB7856" size="5.26">
    <point x="95.5" y="207.5" pressure="0.91"/>
    <point x="96.73" y="207.98" pressure="0.91"/>
  </stroke>
  <stroke id="1361" atlas="0" sx="917" sy="198" w="12" h="11" x="291" y="59" layer="1" colour="#D2CECC" size="5.26">
    <point x="297.5" y="64.5" pressure="0.91"/>
    <point x="296.42" y="63.75" pressure="0.91"/>
  </stroke>
  <stroke id="1362" atlas="0" sx="1326" sy="183" w="11" h="12" x="152" y="89" layer="1" colour="#D7B396" size="5.26">
    <point x="157.5" y="95.5" pressure="0.91"/>
    <point x="158.15" y="94.35" pressure="0.91"/>
  </stroke>
  <stroke id="1363" atlas="0" sx="930" sy="198" w="12" h="11" x="160" y="51" layer="1" colour="#312B10" size="5.26">
    <point x="166.5" y="56.5" pressure="0.91"/>
    <point x="165.49" y="55.66" pressure="0.91"/>
  </stroke>
  <stroke id="1364" atlas="0" sx="1338" sy="183" w="11" h="12" x="268" y="156" layer="1" colour="#807974" size="5.26">
    <point x="273.5" y="162.5" pressure="0.91"/>
    <point x="272.79" y="161.39" pressure="0.91"/>
  </stroke>
  <stroke id="1365" atlas="0" sx="1350" sy="183" w="11" h="12" x="264" y="62" layer="1" colour="#602A15" size="5.26">
    <point x="269.5" y="67.5" pressure="0.91"/>
    <point x="269.58" y="68.81" pressure="0.91"/>
  </stroke>
  <stroke id="1366" atlas="0" sx="1362" sy="183" w="11" h="12" x="89" y="98" layer="1" colour="#000000" size="5.26">
    <point x="94.5" y="104.5" pressure="0.91"/>
    <point x="95.22" y="103.4" pressure="0.91"/>
  </stroke>
  <stroke id="1367" atlas="0" sx="1374" sy="183" w="11" h="12" x="167" y="34" layer="1" colour="#402B0E" size="5.26">
    <point x="172.5" y="39.5" pressure="0.91"/>
    <point x="171.94" y="40.69" pressure="0.91"/>
  </stroke>
  <stroke id="1368" atlas="0" sx="943" sy="198" w="12" h="11" x="291" y="174" layer="1" colour="#000000" size="5.26">
    <point x="296.5" y="179.5" pressure="0.91"/>
    <point x="297.81" y="179.43" pressure="0.91"/>
  </stroke>
  <stroke id="1369" atlas="0" sx="956" sy="198" w="12" h="11" x="86" y="35" layer="1" colour="#A8A397" size="5.26">
    <point x="91.5" y="40.5" pressure="0.91"/>
    <point x="92.52" y="41.33" pressure="0.91"/>
  </stroke>
  <stroke id="1370" atlas="0" sx="1386" sy="183" w="11" h="12" x="20" y="119" layer="1" colour="#8E807A" size="5.26">
    <point x="25.5" y="125.5" pressure="0.91"/>
    <point x="24.79" y="124.4" pressure="0.91"/>
  </stroke>
  <stroke id="1371" atlas="0" sx="969" sy="198" w="12" h="11" x="143" y="174" layer="1" colour="#1D1012" size="5.26">
    <point x="149.5" y="179.5" pressure="0.91"/>
    <point x="148.19" y="179.47" pressure="0.91"/>
  </stroke>
  <stroke id="1372" atlas="0" sx="982" sy="198" w="12" h="11" x="164" y="139" layer="1" colour="#484547" size="5.26">
    <point x="170.5" y="144.5" pressure="0.91"/>
    <point x="169.45" y="145.29" pressure="0.91"/>
  </stroke>
  <stroke id="1373" atlas="0" sx="1398" sy="183" w="11" h="12" x="234" y="151" layer="1" colour="#5B584E" size="5.26">
    <point x="239.5" y="156.5" pressure="0.91"/>
    <point x="238.69" y="157.53" pressure="0.91"/>
  </stroke>
  <stroke id="1374" atlas="0" sx="1410" sy="183" w="11" h="12" x="243" y="109" layer="1" colour="#E4E1E8" size="5.26">
    <point x="248.5" y="115.5" pressure="0.91"/>
    <point x="248.51" y="114.19" pressure="0.91"/>
  </stroke>
  <stroke id="1375" atlas="0" sx="1751" sy="198" w="7" h="11" x="0" y="7" layer="1" colour="#867D96" size="5.26">
    <point x="0.5" y="12.5" pressure="0.91"/>
    <point x="1.76" y="12.11" pressure="0.91"/>
  </stroke>
  <stroke id="1376" atlas="0" sx="1731" sy="198" w="9" h="11" x="0" y="28" layer="1" colour="#706975" size="5.26">
    <point x="3.5" y="33.5" pressure="0.91"/>
    <point x="2.47" y="32.68" pressure="0.91"/>
  </stroke>
  <stroke id="1377" atlas="0" sx="1422" sy="183" w="11" h="12" x="97" y="111" layer="1" colour="#000000" size="5.26">
    <point x="102.5" y="117.5" pressure="0.91"/>
    <point x="102.82" y="116.22" pressure="0.91"/>
  </stroke>
  <stroke id="1378" atlas="0" sx="1434" sy="183" w="11" h="12" x="32" y="97" layer="1" colour="#871A0E" size="5.26">
    <point x="37.5" y="102.5" pressure="0.91"/>
    <point x="37.08" y="103.75" pressure="0.91"/>
  </stroke>
  <stroke id="1379" atlas="0" sx="995" sy="198" w="12" h="11" x="174" y="9" layer="1" colour="#A49A9A" size="5.26">
    <point x="180.5" y="14.5" pressure="0.91"/>
    <point x="179.29" y="15.01" pressure="0.91"/>
  </stroke>
  <stroke id="1380" atlas="0" sx="1446" sy="183" w="11" h="12" x="243" y="106" layer="1" colour="#D7D6DB" size="5.26">
    <point x="248.5" y="112.5" pressure="0.91"/>
    <point x="248.48" y="111.19" pressure="0.91"/>
  </stroke>
  <stroke id="1381" atlas="0" sx="1458" sy="183" w="11" h="12" x="257" y="118" layer="1" colour="#B2AFAF" size="5.26">
    <point x="262.5" y="123.5" pressure="0.91"/>
    <point x="262.76" y="124.79" pressure="0.91"/>
  </stroke>
  <stroke id="1382" atlas="0" sx="17" sy="211" w="12" h="9" x="37" y="0" layer="1" colour="#868384" size="5.26">
    <point x="43.5" y="3.5" pressure="0.91"/>
    <point x="42.29" y="4.01" pressure="0.91"/>
  </stroke>
  <stroke id="1383" atlas="0" sx="327" sy="211" w="11" h="7" x="216" y="233" layer="1" colour="#050013" size="5.26">
    <point x="221.5" y="239.5" pressure="0.91"/>
    <point x="221.56" y="238.19" pressure="0.91"/>
  </stroke>
  <stroke id="1384" atlas="0" sx="1008" sy="198" w="12" h="11" x="150" y="173" layer="1" colour="#340B12" size="5.26">
    <point x="156.5" y="178.5" pressure="0.91"/>
    <point x="155.19" y="178.5" pressure="0.91"/>
  </stroke>
  <stroke id="1385" atlas="0" sx="1021" sy="198" w="12" h="11" x="168" y="141" layer="1" colour="#544E4A" size="5.26">
    <point x="174.5" y="146.5" pressure="0.91"/>
    <point x="173.35" y="145.85" pressure="0.91"/>
  </stroke>
  <stroke id="1386" atlas="0" sx="412" sy="211" w="11" h="6" x="297" y="0" layer="1" colour="#AD9F98" size="5.26">
    <point x="302.5" y="0.5" pressure="0.91"/>
    <point x="302.25" y="0.0" pressure="0.91"/>
  </stroke>
  <stroke id="1387" atlas="0" sx="1470" sy="183" w="11" h="12" x="258" y="11" layer="1" colour="#331A02" size="5.26">
    <point x="263.5" y="17.5" pressure="0.91"/>
    <point x="263.23" y="16.21" pressure="0.91"/>
  </stroke>
  <stroke id="1388" atlas="0" sx="1482" sy="183" w="11" h="12" x="241" y="128" layer="1" colour="#C2BFC5" size="5.26">
    <point x="246.5" y="134.5" pressure="0.91"/>
    <point x="247.14" y="133.35" pressure="0.91"/>
  </stroke>
  <stroke id="1389" atlas="0" sx="1494" sy="183" w="11" h="12" x="79" y="128" layer="1" colour="#67565F" size="5.26">
    <point x="84.5" y="133.5" pressure="0.91"/>
    <point x="85.17" y="134.63" pressure="0.91"/>
  </stroke>
  <stroke id="1390" atlas="0" sx="1506" sy="183" w="11" h="12" x="69" y="145" layer="1" colour="#EA534E" size="5.26">
    <point x="74.5" y="151.5" pressure="0.91"/>
    <point x="73.76" y="150.42" pressure="0.91"/>
  </stroke>
  <stroke id="1391" atlas="0" sx="1518" sy="183" w="11" h="12" x="33" y="110" layer="1" colour="#910F17" size="5.26">
    <point x="38.5" y="115.5" pressure="0.91"/>
    <point x="38.76" y="116.79" pressure="0.91"/>
  </stroke>
  <stroke id="1392" atlas="0" sx="1637" sy="198" w="11" h="11" x="192" y="1" layer="1" colour="#DFD4D0" size="5.26">
    <point x="197.5" y="6.5" pressure="0.91"/>
    <point x="196.55" y="7.41" pressure="0.91"/>
  </stroke>
  <stroke id="1393" atlas="0" sx="1530" sy="183" w="11" h="12" x="174" y="148" layer="1" colour="#615858" size="5.26">
    <point x="179.5" y="153.5" pressure="0.91"/>
    <point x="179.51" y="154.81" pressure="0.91"/>
  </stroke>
  <stroke id="1394" atlas="0" sx="1759" sy="198" w="7" h="11" x="313" y="78" layer="1" colour="#9F9C9A" size="5.26">
    <point x="319.5" y="83.5" pressure="0.91"/>
    <point x="318.4" y="82.78" pressure="0.91"/>
  </stroke>
  <stroke id="1395" atlas="0" sx="1767" sy="198" w="7" h="11" x="0" y="107" layer="1" colour="#CDC4CB" size="5.26">
    <point x="0.5" y="112.5" pressure="0.91"/>
    <point x="1.77" y="112.16" pressure="0.91"/>
  </stroke>
  <stroke id="1396" atlas="0" sx="1034" sy="198" w="12" h="11" x="129" y="48" layer="1" colour="#E0BCB5" size="5.26">
    <point x="135.5" y="53.5" pressure="0.91"/>
    <point x="134.19" y="53.49" pressure="0.91"/>
  </stroke>
  <stroke id="1397" atlas="0" sx="1047" sy="198" w="12" h="11" x="157" y="6" layer="1" colour="#E2D7D7" size="5.26">
    <point x="162.5" y="11.5" pressure="0.91"/>
    <point x="163.76" y="11.88" pressure="0.91"/>
  </stroke>
  <stroke id="1398" atlas="0" sx="1542" sy="183" w="11" h="12" x="17" y="206" layer="1" colour="#DC747C" size="5.26">
    <point x="22.5" y="212.5" pressure="0.91"/>
    <point x="21.72" y="211.44" pressure="0.91"/>
  </stroke>
  <stroke id="1399" atlas="0" sx="279" sy="211" w="11" h="8" x="295" y="232" layer="1" colour="#1D1D1D" size="5.26">
    <point x="300.5" y="238.5" pressure="0.91"/>
    <point x="300.08" y="237.25" pressure="0.91"/>
  </stroke>
  <stroke id="1400" atlas="0" sx="1649" sy="198" w="11" h="11" x="115" y="198" layer="1" colour="#DA6735" size="5.26">
    <point x="120.5" y="203.5" pressure="0.91"/>
    <point x="121.47" y="204.39" pressure="0.91"/>
  </stroke>
  <stroke id="1401" atlas="0" sx="1060" sy="198" w="12" h="11" x="87" y="147" layer="1" colour="#43261B" size="5.26">
    <point x="92.5" y="152.5" pressure="0.91"/>
    <point x="93.76" y="152.86" pressure="0.91"/>
  </stroke>
  <stroke id="1402" atlas="0" sx="1554" sy="183" w="11" h="12" x="76" y="198" layer="1" colour="#FE6550" size="5.26">
    <point x="81.5" y="203.5" pressure="0.91"/>
    <point x="81.67" y="204.8" pressure="0.91"/>
  </stroke>
  <stroke id="1403" atlas="0" sx="1073" sy="198" w="12" h="11" x="99" y="37" layer="1" colour="#8B6F4A" size="5.26">
    <point x="105.5" y="42.5" pressure="0.91"/>
    <point x="104.2" y="42.33" pressure="0.91"/>
  </stroke>
  <stroke id="1404" atlas="0" sx="1566" sy="183" w="11" h="12" x="207" y="193" layer="1" colour="#94220D" size="5.26">
    <point x="212.5" y="198.5" pressure="0.91"/>
    <point x="212.51" y="199.81" pressure="0.91"/>
  </stroke>
  <stroke id="1405" atlas="0" sx="1578" sy="183" w="11" h="12" x="232" y="137" layer="1" colour="#AAA6AB" size="5.26">
    <point x="237.5" y="143.5" pressure="0.91"/>
    <point x="238.07" y="142.31" pressure="0.91"/>
  </stroke>
  <stroke id="1406" atlas="0" sx="1590" sy="183" w="11" h="12" x="103" y="40" layer="1" colour="#979156" size="5.26">
    <point x="108.5" y="46.5" pressure="0.91"/>
    <point x="108.37" y="45.19" pressure="0.91"/>
  </stroke>
  <stroke id="1407" atlas="0" sx="1602" sy="183" w="11" h="12" x="286" y="63" layer="1" colour="#D2CCC9" size="5.26">
    <point x="291.5" y="69.5" pressure="0.91"/>
    <point x="291.5" y="68.19" pressure="0.91"/>
  </stroke>
  <stroke id="1408" atlas="0" sx="1086" sy="198" w="12" h="11" x="249" y="228" layer="1" colour="#0F0805" size="5.26">
    <point x="254.5" y="233.5" pressure="0.91"/>
    <point x="255.81" y="233.43" pressure="0.91"/>
  </stroke>
  <stroke id="1409" atlas="0" sx="1099" sy="198" w="12" h="11" x="140" y="12" layer="1" colour="#A59976" size="5.26">
    <point x="145.5" y="17.5" pressure="0.91"/>
    <point x="146.77" y="17.16" pressure="0.91"/>
  </stroke>
  <stroke id="1410" atlas="0" sx="1112" sy="198" w="12" h="11" x="133" y="72" layer="1" colour="#DDAEA1" size="5.26">
    <point x="139.5" y="77.5" pressure="0.91"/>
    <point x="138.19" y="77.63" pressure="0.91"/>
  </stroke>
  <stroke id="1411" atlas="0" sx="1661" sy="198" w="11" h="11" x="105" y="110" layer="1" colour="#000000" size="5.26">
    <point x="110.5" y="115.5" pressure="0.91"/>
    <point x="109.61" y="116.47" pressure="0.91"/>
  </stroke>
  <stroke id="1412" atlas="0" sx="60" sy="198" w="7" h="12" x="0" y="206" layer="1" colour="#D1C5CD" size="5.26">
    <point x="1.5" y="212.5" pressure="0.91"/>
    <point x="1.02" y="211.27" pressure="0.91"/>
  </stroke>
  <stroke id="1413" atlas="0" sx="1125" sy="198" w="12" h="11" x="37" y="155" layer="1" colour="#F6995B" size="5.26">
    <point x="42.5" y="160.5" pressure="0.91"/>
    <point x="43.8" y="160.29" pressure="0.91"/>
  </stroke>
  <stroke id="1414" atlas="0" sx="1138" sy="198" w="12" h="11" x="106" y="211" layer="1" colour="#E7925E" size="5.26">
    <point x="111.5" y="216.5" pressure="0.91"/>
    <point x="112.8" y="216.69" pressure="0.91"/>
  </stroke>
  <stroke id="1415" atlas="0" sx="1614" sy="183" w="11" h="12" x="191" y="202" layer="1" colour="#C64D34" size="5.26">
    <point x="196.5" y="208.5" pressure="0.91"/>
    <point x="196.33" y="207.2" pressure="0.91"/>
  </stroke>
  <stroke id="1416" atlas="0" sx="1151" sy="198" w="12" h="11" x="106" y="208" layer="1" colour="#FF6F5B" size="5.26">
    <point x="111.5" y="213.5" pressure="0.91"/>
    <point x="112.64" y="212.84" pressure="0.91"/>
  </stroke>
  <stroke id="1417" atlas="0" sx="1164" sy="198" w="12" h="11" x="147" y="45" layer="1" colour="#886F33" size="5.26">
    <point x="153.5" y="50.5" pressure="0.91"/>
    <point x="152.48" y="49.66" pressure="0.91"/>
  </stroke>
  <stroke id="1418" atlas="0" sx="1177" sy="198" w="12" h="11" x="187" y="11" layer="1" colour="#B5ACA9" size="5.26">
    <point x="192.5" y="16.5" pressure="0.91"/>
    <point x="193.62" y="17.18" pressure="0.91"/>
  </stroke>
  <stroke id="1419" atlas="0" sx="1190" sy="198" w="12" h="11" x="107" y="204" layer="1" colour="#F9564B" size="5.26">
    <point x="113.5" y="209.5" pressure="0.91"/>
    <point x="112.38" y="208.81" pressure="0.91"/>
  </stroke>
  <stroke id="1420" atlas="0" sx="1203" sy="198" w="12" h="11" x="304" y="203" layer="1" colour="#181818" size="5.26">
    <point x="309.5" y="208.5" pressure="0.91"/>
    <point x="310.82" y="208.5" pressure="0.91"/>
  </stroke>
  <stroke id="1421" atlas="0" sx="424" sy="211" w="11" h="6" x="259" y="234" layer="1" colour="#000000" size="5.26">
    <point x="264.5" y="239.5" pressure="0.91"/>
    <point x="265.38" y="239.99" pressure="0.91"/>
  </stroke>
  <stroke id="1422" atlas="0" sx="1216" sy="198" w="12" h="11" x="248" y="31" layer="1" colour="#705946" size="5.26">
    <point x="253.5" y="36.5" pressure="0.91"/>
    <point x="254.81" y="36.53" pressure="0.91"/>
  </stroke>
  <stroke id="1423" atlas="0" sx="339" sy="211" w="11" h="7" x="50" y="233" layer="1" colour="#E53F41" size="5.26">
    <point x="55.5" y="239.5" pressure="0.91"/>
    <point x="55.46" y="238.19" pressure="0.91"/>
  </stroke>
  <stroke id="1424" atlas="0" sx="1626" sy="183" w="11" h="12" x="62" y="161" layer="1" colour="#FFA945" size="5.26">
    <point x="67.5" y="167.5" pressure="0.91"/>
    <point x="67.01" y="166.28" pressure="0.91"/>
  </stroke>
  <stroke id="1425" atlas="0" sx="1229" sy="198" w="12" h="11" x="167" y="129" layer="1" colour="#090707" size="5.26">
    <point x="173.5" y="134.5" pressure="0.91"/>
    <point x="172.48" y="133.67" pressure="0.91"/>
  </stroke>
  <stroke id="1426" atlas="0" sx="1638" sy="183" w="11" h="12" x="18" y="159" layer="1" colour="#C4A197" size="5.26">
    <point x="23.5" y="164.5" pressure="0.91"/>
    <point x="24.13" y="165.65" pressure="0.91"/>
  </stroke>
  <stroke id="1427" atlas="0" sx="1650" sy="183" w="11" h="12" x="43" y="77" layer="1" colour="#AEA59D" size="5.26">
    <point x="48.5" y="82.5" pressure="0.91"/>
    <point x="48.97" y="83.73" pressure="0.91"/>
  </stroke>
  <stroke id="1428" atlas="0" sx="1242" sy="198" w="12" h="11" x="122" y="130" layer="1" colour="#040302" size="5.26">
    <point x="128.5" y="135.5" pressure="0.91"/>
    <point x="127.2" y="135.71" pressure="0.91"/>
  </stroke>
  <stroke id="1429" atlas="0" sx="1662" sy="183" w="11" h="12" x="260" y="4" layer="1" colour="#472F02" size="5.26">
    <point x="265.5" y="10.5" pressure="0.91"/>
    <point x="265.36" y="9.19" pressure="0.91"/>
  </stroke>
  <stroke id="1430" atlas="0" sx="1674" sy="183" w="11" h="12" x="217" y="120" layer="1" colour="#F0E8E3" size="5.26">
    <point x="222.5" y="126.5" pressure="0.91"/>
    <point x="221.75" y="125.42" pressure="0.91"/>
  </stroke>
  <stroke id="1431" atlas="0" sx="1686" sy="183" w="11" h="12" x="243" y="73" layer="1" colour="#AFAEAF" size="5.26">
    <point x="248.5" y="79.5" pressure="0.91"/>
    <point x="248.51" y="78.19" pressure="0.91"/>
  </stroke>
  <stroke id="1432" atlas="0" sx="1698" sy="183" w="11" h="12" x="193" y="44" layer="1" colour="#C1B6B3" size="5.26">
    <point x="198.5" y="50.5" pressure="0.91"/>
    <point x="199.18" y="49.38" pressure="0.91"/>
  </stroke>
  <stroke id="1433" atlas="0" sx="1710" sy="183" w="11" h="12" x="274" y="23" layer="1" colour="#DDD9D5" size="5.26">
    <point x="279.5" y="29.5" pressure="0.91"/>
    <point x="279.45" y="28.19" pressure="0.91"/>
  </stroke>
  <stroke id="1434" atlas="0" sx="1255" sy="198" w="12" h="11" x="63" y="78" layer="1" colour="#A09893" size="5.26">
    <point x="69.5" y="83.5" pressure="0.91"/>
    <point x="68.22" y="83.79" pressure="0.91"/>
  </stroke>
  <stroke id="1435" atlas="0" sx="1722" sy="183" w="11" h="12" x="183" y="58" layer="1" colour="#A59591" size="5.26">
    <point x="188.5" y="63.5" pressure="0.91"/>
    <point x="188.06" y="64.74" pressure="0.91"/>
  </stroke>
  <stroke id="1436" atlas="0" sx="1734" sy="183" w="11" h="12" x="249" y="4" layer="1" colour="#784A05" size="5.26">
    <point x="254.5" y="10.5" pressure="0.91"/>
    <point x="254.67" y="9.2" pressure="0.91"/>
  </stroke>
  <stroke id="1437" atlas="0" sx="1268" sy="198" w="12" h="11" x="20" y="44" layer="1" colour="#0C0513" size="5.26">
    <point x="25.5" y="49.5" pressure="0.91"/>
    <point x="26.53" y="48.68" pressure="0.91"/>
  </stroke>
  <stroke id="1438" atlas="0" sx="1281" sy="198" w="12" h="11" x="190" y="129" layer="1" colour="#E3D8D9" size="5.26">
    <point x="195.5" y="134.5" pressure="0.91"/>
    <point x="196.81" y="134.5" pressure="0.91"/>
  </stroke>
  <stroke id="1439" atlas="0" sx="1746" sy="183" w="11" h="12" x="268" y="102" layer="1" colour="#665F5A" size="5.26">
    <point x="273.5" y="107.5" pressure="0.91"/>
    <point x="273.55" y="108.81" pressure="0.91"/>
  </stroke>
  <stroke id="1440" atlas="0" sx="1294" sy="198" w="12" h="11" x="136" y="95" layer="1" colour="#B1837D" size="5.26">
    <point x="142.5" y="100.5" pressure="0.91"/>
    <point x="141.41" y="99.76" pressure="0.91"/>
  </stroke>
  <stroke id="1441" atlas="0" sx="1307" sy="198" w="12" h="11" x="177" y="190" layer="1" colour="#90211B" size="5.26">
    <point x="182.5" y="195.5" pressure="0.91"/>
    <point x="183.81" y="195.43" pressure="0.91"/>
  </stroke>
  <stroke id="1442" atlas="0" sx="1758" sy="183" w="11" h="12" x="88" y="80" layer="1" colour="#D8CECE" size="5.26">
    <point x="93.5" y="85.5" pressure="0.91"/>
    <point x="93.36" y="86.81" pressure="0.91"/>
  </stroke>
  <stroke id="1443" atlas="0" sx="1770" sy="183" w="11" h="12" x="83" y="210" layer="1" colour="#C26243" size="5.26">
    <point x="88.5" y="215.5" pressure="0.91"/>
    <point x="88.12" y="216.76" pressure="0.91"/>
  </stroke>
  <stroke id="1444" atlas="0" sx="1320" sy="198" w="12" h="11" x="281" y="207" layer="1" colour="#171717" size="5.26">
    <point x="286.5" y="212.5" pressure="0.91"/>
    <point x="287.82" y="212.5" pressure="0.91"/>
  </stroke>
  <stroke id="1445" atlas="0" sx="1333" sy="198" w="12" h="11" x="133" y="48" layer="1" colour="#C4AB98" size="5.26">
    <point x="139.5" y="53.5" pressure="0.91"/>
    <point x="138.2" y="53.29" pressure="0.91"/>
  </stroke>
  <stroke id="1446" atlas="0" sx="75" sy="198" w="6" h="12" x="0" y="168" layer="1" colour="#7E190F" size="5.26">
    <point x="0.5" y="174.5" pressure="0.91"/>
    <point x="0.55" y="173.19" pressure="0.91"/>
  </stroke>
  <stroke id="1447" atlas="0" sx="351" sy="211" w="11" h="7" x="204" y="0" layer="1" colour="#CAC4C2" size="5.26">
    <point x="209.5" y="0.5" pressure="0.91"/>
    <point x="209.18" y="1.77" pressure="0.91"/>
  </stroke>
  <stroke id="1448" atlas="0" sx="1782" sy="183" w="11" h="12" x="108" y="101" layer="1" colour="#3D2119" size="5.26">
    <point x="113.5" y="106.5" pressure="0.91"/>
    <point x="113.67" y="107.8" pressure="0.91"/>
  </stroke>
  <stroke id="1449" atlas="0" sx="1794" sy="183" w="11" h="12" x="77" y="68" layer="1" colour="#A19797" size="5.26">
    <point x="82.5" y="73.5" pressure="0.91"/>
    <point x="81.75" y="74.58" pressure="0.91"/>
  </stroke>
  <stroke id="1450" atlas="0" sx="1346" sy="198" w="12" h="11" x="266" y="169" layer="1" colour="#6C635F" size="5.26">
    <point x="271.5" y="174.5" pressure="0.91"/>
    <point x="272.79" y="174.74" pressure="0.91"/>
  </stroke>
  <stroke id="1451" atlas="0" sx="1806" sy="183" w="11" h="12" x="64" y="53" layer="1" colour="#E0D1CE" size="5.26">
    <point x="69.5" y="58.5" pressure="0.91"/>
    <point x="69.38" y="59.81" pressure="0.91"/>
  </stroke>
  <stroke id="1452" atlas="0" sx="1359" sy="198" w="12" h="11" x="218" y="58" layer="1" colour="#CCBEB9" size="5.26">
    <point x="224.5" y="63.5" pressure="0.91"/>
    <point x="223.22" y="63.21" pressure="0.91"/>
  </stroke>
  <stroke id="1453" atlas="0" sx="1372" sy="198" w="12" h="11" x="257" y="48" layer="1" colour="#6B4508" size="5.26">
    <point x="262.5" y="53.5" pressure="0.91"/>
    <point x="263.65" y="52.87" pressure="0.91"/>
  </stroke>
  <stroke id="1454" atlas="0" sx="1818" sy="183" w="11" h="12" x="204" y="219" layer="1" colour="#870E18" size="5.26">
    <point x="209.5" y="225.5" pressure="0.91"/>
    <point x="210.34" y="224.49" pressure="0.91"/>
  </stroke>
  <stroke id="1455" atlas="0" sx="363" sy="211" w="11" h="7" x="21" y="233" layer="1" colour="#E79276" size="5.26">
    <point x="26.5" y="239.5" pressure="0.91"/>
    <point x="26.16" y="238.23" pressure="0.91"/>
  </stroke>
  <stroke id="1456" atlas="0" sx="1830" sy="183" w="11" h="12" x="280" y="34" layer="1" colour="#BBB7B8" size="5.26">
    <point x="285.5" y="39.5" pressure="0.91"/>
    <point x="285.73" y="40.79" pressure="0.91"/>
  </stroke>
  <stroke id="1457" atlas="0" sx="1842" sy="183" w="11" h="12" x="78" y="172" layer="1" colour="#CC473E" size="5.26">
    <point x="83.5" y="177.5" pressure="0.91"/>
    <point x="83.79" y="178.78" pressure="0.91"/>
  </stroke>
  <stroke id="1458" atlas="0" sx="1385" sy="198" w="12" h="11" x="236" y="218" layer="1" colour="#A3A29D" size="5.26">
    <point x="242.5" y="223.5" pressure="0.91"/>
    <point x="241.23" y="223.82" pressure="0.91"/>
  </stroke>
  <stroke id="1459" atlas="0" sx="1854" sy="183" w="11" h="12" x="19" y="87" layer="1" colour="#58081D" size="5.26">
    <point x="24.5" y="92.5" pressure="0.91"/>
    <point x="24.12" y="93.76" pressure="0.91"/>
  </stroke>
  <stroke id="1460" atlas="0" sx="1866" sy="183" w="11" h="12" x="219" y="195" layer="1" colour="#B8877E" size="5.26">
    <point x="224.5" y="200.5" pressure="0.91"/>
    <point x="224.86" y="201.76" pressure="0.91"/>
  </stroke>
  <stroke id="1461" atlas="0" sx="375" sy="211" w="11" h="7" x="241" y="0" layer="1" colour="#D2BFBD" size="5.26">
    <point x="246.5" y="1.5" pressure="0.91"/>
    <point x="245.53" y="0.61" pressure="0.91"/>
  </stroke>
  <stroke id="1462" atlas="0" sx="1398" sy="198" w="12" h="11" x="144" y="48" layer="1" colour="#E4AD98" size="5.26">
    <point x="150.5" y="53.5" pressure="0.91"/>
    <point x="149.22" y="53.19" pressure="0.91"/>
  </stroke>
  <stroke id="1463" atlas="0" sx="1878" sy="183" w="11" h="12" x="28" y="80" layer="1" colour="#7F322E" size="5.26">
    <point x="33.5" y="85.5" pressure="0.91"/>
    <point x="34.26" y="86.57" pressure="0.91"/>
  </stroke>
  <stroke id="1464" atlas="0" sx="1411" sy="198" w="12" h="11" x="262" y="57" layer="1" colour="#573404" size="5.26">
    <point x="267.5" y="62.5" pressure="0.91"/>
    <point x="268.74" y="62.93" pressure="0.91"/>
  </stroke>
  <stroke id="1465" atlas="0" sx="1890" sy="183" w="11" h="12" x="262" y="90" layer="1" colour="#3A0E04" size="5.26">
    <point x="267.5" y="95.5" pressure="0.91"/>
    <point x="267.94" y="96.74" pressure="0.91"/>
  </stroke>
  <stroke id="1466" atlas="0" sx="1424" sy="198" w="12" h="11" x="255" y="192" layer="1" colour="#000000" size="5.26">
    <point x="260.5" y="197.5" pressure="0.91"/>
    <point x="261.82" y="197.5" pressure="0.91"/>
  </stroke>
  <stroke id="1467" atlas="0" sx="1902" sy="183" w="11" h="12" x="297" y="159" layer="1" colour="#867E7D" size="5.26">
    <point x="302.5" y="165.5" pressure="0.91"/>
    <point x="303.23" y="164.41" pressure="0.91"/>
  </stroke>
  <stroke id="1468" atlas="0" sx="82" sy="198" w="6" h="12" x="0" y="219" layer="1" colour="#E5D8E1" size="5.26">
    <point x="0.5" y="225.5" pressure="0.91"/>
    <point x="0.6" y="224.19" pressure="0.91"/>
  </stroke>
  <stroke id="1469" atlas="0" sx="1914" sy="183" w="11" h="12" x="3" y="104" layer="1" colour="#AEA3A4" size="5.26">
    <point x="8.5" y="110.5" pressure="0.91"/>
    <point x="8.52" y="109.19" pressure="0.91"/>
  </stroke>
  <stroke id="1470" atlas="0" sx="1926" sy="183" w="11" h="12" x="21" y="3" layer="1" colour="#736D61" size="5.26">
    <point x="26.5" y="9.5" pressure="0.91"/>
    <point x="26.42" y="8.19" pressure="0.91"/>
  </stroke>
  <stroke id="1471" atlas="0" sx="1437" sy="198" w="12" h="11" x="188" y="24" layer="1" colour="#CFC4C3" size="5.26">
    <point x="194.5" y="29.5" pressure="0.91"/>
    <point x="193.19" y="29.44" pressure="0.91"/>
  </stroke>
  <stroke id="1472" atlas="0" sx="1938" sy="183" w="11" h="12" x="293" y="39" layer="1" colour="#979596" size="5.26">
    <point x="298.5" y="45.5" pressure="0.91"/>
    <point x="297.82" y="44.37" pressure="0.91"/>
  </stroke>
  <stroke id="1473" atlas="0" sx="1673" sy="198" w="11" h="11" x="190" y="226" layer="1" colour="#6A5B81" size="5.26">
    <point x="195.5" y="231.5" pressure="0.91"/>
    <point x="194.57" y="230.57" pressure="0.91"/>
  </stroke>
  <stroke id="1474" atlas="0" sx="1450" sy="198" w="12" h="11" x="141" y="137" layer="1" colour="#000000" size="5.26">
    <point x="146.5" y="142.5" pressure="0.91"/>
    <point x="147.79" y="142.25" pressure="0.91"/>
  </stroke>
  <stroke id="1475" atlas="0" sx="387" sy="211" w="11" h="7" x="225" y="0" layer="1" colour="#ECDDDC" size="5.26">
    <point x="230.5" y="1.5" pressure="0.91"/>
    <point x="230.2" y="0.22" pressure="0.91"/>
  </stroke>
  <stroke id="1476" atlas="0" sx="30" sy="211" w="11" h="9" x="77" y="231" layer="1" colour="#D46755" size="5.26">
    <point x="82.5" y="237.5" pressure="0.91"/>
    <point x="82.62" y="236.19" pressure="0.91"/>
  </stroke>
  <stroke id="1477" atlas="0" sx="1463" sy="198" w="12" h="11" x="189" y="66" layer="1" colour="#DFD6C6" size="5.26">
    <point x="195.5" y="71.5" pressure="0.91"/>
    <point x="194.19" y="71.36" pressure="0.91"/>
  </stroke>
  <stroke id="1478" atlas="0" sx="1950" sy="183" w="11" h="12" x="191" y="95" layer="1" colour="#E7DED8" size="5.26">
    <point x="196.5" y="101.5" pressure="0.91"/>
    <point x="196.85" y="100.23" pressure="0.91"/>
  </stroke>
  <stroke id="1479" atlas="0" sx="1962" sy="183" w="11" h="12" x="87" y="166" layer="1" colour="#F23534" size="5.26">
    <point x="92.5" y="172.5" pressure="0.91"/>
    <point x="91.8" y="171.39" pressure="0.91"/>
  </stroke>
  <stroke id="1480" atlas="0" sx="1974" sy="183" w="11" h="12" x="308" y="137" layer="1" colour="#BAB5AA" size="5.26">
    <point x="313.5" y="143.5" pressure="0.91"/>
    <point x="314.03" y="142.29" pressure="0.91"/>
  </stroke>
  <stroke id="1481" atlas="0" sx="1986" sy="183" w="11" h="12" x="212" y="28" layer="1" colour="#E0D6CA" size="5.26">
    <point x="217.5" y="34.5" pressure="0.91"/>
    <point x="217.14" y="33.23" pressure="0.91"/>
  </stroke>
  <stroke id="1482" atlas="0" sx="1741" sy="198" w="9" h="11" x="311" y="136" layer="1" colour="#736D6A" size="5.26">
    <point x="316.5" y="141.5" pressure="0.91"/>
    <point x="317.44" y="140.58" pressure="0.91"/>
  </stroke>
  <stroke id="1483" atlas="0" sx="1476" sy="198" w="12" h="11" x="171" y="45" layer="1" colour="#34260E" size="5.26">
    <point x="176.5" y="50.5" pressure="0.91"/>
    <point x="177.81" y="50.55" pressure="0.91"/>
  </stroke>
  <stroke id="1484" atlas="0" sx="1998" sy="183" w="11" h="12" x="130" y="38" layer="1" colour="#875D42" size="5.26">
    <point x="135.5" y="43.5" pressure="0.91"/>
    <point x="135.26" y="44.79" pressure="0.91"/>
  </stroke>
  <stroke id="1485" atlas="0" sx="1489" sy="198" w="12" h="11" x="234" y="207" layer="1" colour="#000000" size="5.26">
    <point x="240.5" y="212.5" pressure="0.91"/>
    <point x="239.2" y="212.67" pressure="0.91"/>
  </stroke>
  <stroke id="1486" atlas="0" sx="2010" sy="183" w="11" h="12" x="35" y="113" layer="1" colour="#861C0F" size="5.26">
    <point x="40.5" y="118.5" pressure="0.91"/>
    <point x="40.72" y="119.8" pressure="0.91"/>
  </stroke>
  <stroke id="1487" atlas="0" sx="1502" sy="198" w="12" h="11" x="39" y="191" layer="1" colour="#E69355" size="5.26">
    <point x="44.5" y="196.5" pressure="0.91"/>
    <point x="45.81" y="196.62" pressure="0.91"/>
  </stroke>
  <stroke id="1488" atlas="0" sx="1685" sy="198" w="11" h="11" x="169" y="117" layer="1" colour="#615960" size="5.26">
    <point x="174.5" y="122.5" pressure="0.91"/>
    <point x="175.38" y="123.48" pressure="0.91"/>
  </stroke>
  <stroke id="1489" atlas="0" sx="1515" sy="198" w="12" h="11" x="296" y="213" layer="1" colour="#181818" size="5.26">
    <point x="301.5" y="218.5" pressure="0.91"/>
    <point x="302.82" y="218.5" pressure="0.91"/>
  </stroke>
  <stroke id="1490" atlas="0" sx="1528" sy="198" w="12" h="11" x="212" y="226" layer="1" colour="#170805" size="5.26">
    <point x="218.5" y="231.5" pressure="0.91"/>
    <point x="217.21" y="231.77" pressure="0.91"/>
  </stroke>
  <stroke id="1491" atlas="0" sx="2022" sy="183" w="11" h="12" x="186" y="21" layer="1" colour="#F0E3E1" size="5.26">
    <point x="191.5" y="27.5" pressure="0.91"/>
    <point x="190.68" y="26.47" pressure="0.91"/>
  </stroke>
  <stroke id="1492" atlas="0" sx="2034" sy="183" w="11" h="12" x="17" y="66" layer="1" colour="#030106" size="5.26">
    <point x="22.5" y="71.5" pressure="0.91"/>
    <point x="22.13" y="72.76" pressure="0.91"/>
  </stroke>
  <stroke id="1493" atlas="0" sx="1697" sy="198" w="11" h="11" x="283" y="229" layer="1" colour="#D7CFCE" size="5.26">
    <point x="288.5" y="234.5" pressure="0.91"/>
    <point x="287.53" y="233.61" pressure="0.91"/>
  </stroke>
  <stroke id="1494" atlas="0" sx="0" sy="198" w="11" h="12" x="8" y="186" layer="1" colour="#8D1032" size="5.26">
    <point x="13.5" y="192.5" pressure="0.91"/>
    <point x="13.35" y="191.19" pressure="0.91"/>
  </stroke>
  <stroke id="1495" atlas="0" sx="12" sy="198" w="11" h="12" x="287" y="86" layer="1" colour="#CBC8BE" size="5.26">
    <point x="292.5" y="92.5" pressure="0.91"/>
    <point x="292.1" y="91.25" pressure="0.91"/>
  </stroke>
  <stroke id="1496" atlas="0" sx="24" sy="198" w="11" h="12" x="279" y="92" layer="1" colour="#B5AFA5" size="5.26">
    <point x="284.5" y="97.5" pressure="0.91"/>
    <point x="284.49" y="98.81" pressure="0.91"/>
  </stroke>
  <stroke id="1497" atlas="0" sx="36" sy="198" w="11" h="12" x="220" y="167" layer="1" colour="#B4ACA6" size="5.26">
    <point x="225.5" y="173.5" pressure="0.91"/>
    <point x="225.89" y="172.25" pressure="0.91"/>
  </stroke>
  <stroke id="1498" atlas="0" sx="1709" sy="198" w="11" h="11" x="82" y="128" layer="1" colour="#6C5F62" size="5.26">
    <point x="87.5" y="133.5" pressure="0.91"/>
    <point x="88.44" y="134.42" pressure="0.91"/>
  </stroke>
  <stroke id="1499" atlas="0" sx="48" sy="198" w="11" h="12" x="5" y="38" layer="1" colour="#3C2674" size="5.26">
    <point x="10.5" y="44.5" pressure="0.91"/>
    <point x="10.54" y="43.19" pressure="0.91"/>
  </stroke>
</painting>
