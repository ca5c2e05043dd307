<?xml version="1.0" encoding="UTF-8"?>
<painting version="1" width="320" height="240" image="painting.png">
  <atlas id="0" file="strokes-0.png"/>
  <stroke id="0" atlas="0" sx="1642" sy="169" w="57" h="36" x="258" y="175" layer="0" colour="#937B6D" size="17.16">
    <point x="269.5" y="186.5" pressure="0.77"/>
    <point x="272.04" y="194.7" pressure="0.89"/>
    <point x="279.49" y="198.96" pressure="0.97"/>
    <point x="287.62" y="196.23" pressure="1.0"/>
    <point x="295.97" y="198.19" pressure="0.97"/>
    <point x="303.65" y="194.36" pressure="0.89"/>
    <point x="300.5" y="186.38" pressure="0.77"/>
  </stroke>
  <stroke id="1" atlas="0" sx="1999" sy="117" w="46" h="43" x="20" y="61" layer="0" colour="#764929" size="17.16">
    <point x="54.5" y="72.5" pressure="0.79"/>
    <point x="50.86" y="80.27" pressure="0.94"/>
    <point x="42.29" y="80.53" pressure="1.0"/>
    <point x="35.63" y="85.94" pressure="0.94"/>
    <point x="30.96" y="93.14" pressure="0.79"/>
  </stroke>
  <stroke id="2" atlas="0" sx="836" sy="117" w="34" h="49" x="118" y="24" layer="0" colour="#957258" size="17.16">
    <point x="140.5" y="35.5" pressure="0.79"/>
    <point x="132.04" y="36.92" pressure="0.94"/>
    <point x="132.6" y="45.48" pressure="1.0"/>
    <point x="132.54" y="54.06" pressure="0.94"/>
    <point x="129.16" y="61.94" pressure="0.79"/>
  </stroke>
  <stroke id="3" atlas="0" sx="296" sy="213" w="52" h="33" x="224" y="124" layer="0" colour="#84654E" size="17.16">
    <point x="264.5" y="142.5" pressure="0.79"/>
    <point x="256.01" y="141.26" pressure="0.94"/>
    <point x="249.39" y="135.8" pressure="1.0"/>
    <point x="242.48" y="140.89" pressure="0.94"/>
    <point x="235.09" y="145.25" pressure="0.79"/>
  </stroke>
  <stroke id="4" atlas="0" sx="1106" sy="0" w="19" h="62" x="0" y="0" layer="0" colour="#977A67" size="17.16">
    <point x="7.5" y="50.5" pressure="0.78"/>
    <point x="5.55" y="42.14" pressure="0.91"/>
    <point x="4.3" y="33.66" pressure="0.99"/>
    <point x="3.26" y="25.14" pressure="0.99"/>
    <point x="3.97" y="16.59" pressure="0.91"/>
    <point x="3.37" y="8.03" pressure="0.78"/>
  </stroke>
  <stroke id="5" atlas="0" sx="1847" sy="0" w="35" h="52" x="135" y="44" layer="0" colour="#926238" size="17.16">
    <point x="158.5" y="55.5" pressure="0.79"/>
    <point x="156.41" y="63.82" pressure="0.94"/>
    <point x="153.77" y="71.99" pressure="1.0"/>
    <point x="147.32" y="77.64" pressure="0.94"/>
    <point x="152.05" y="84.8" pressure="0.79"/>
  </stroke>
  <stroke id="6" atlas="0" sx="839" sy="213" w="40" h="31" x="172" y="0" layer="0" colour="#63422C" size="17.16">
    <point x="185.5" y="0.5" pressure="0.79"/>
    <point x="183.93" y="8.94" pressure="0.94"/>
    <point x="188.76" y="16.03" pressure="1.0"/>
    <point x="196.56" y="12.44" pressure="0.94"/>
    <point x="200.45" y="20.09" pressure="0.79"/>
  </stroke>
  <stroke id="7" atlas="0" sx="1581" sy="117" w="60" h="44" x="0" y="78" layer="0" colour="#A1795C" size="17.16">
    <point x="48.5" y="89.5" pressure="0.77"/>
    <point x="40.11" y="91.3" pressure="0.89"/>
    <point x="33.55" y="96.83" pressure="0.97"/>
    <point x="26.0" y="100.92" pressure="1.0"/>
    <point x="18.35" y="104.8" pressure="0.97"/>
    <point x="11.41" y="109.83" pressure="0.89"/>
    <point x="2.9" y="110.95" pressure="0.77"/>
  </stroke>
  <stroke id="8" atlas="0" sx="489" sy="117" w="32" h="50" x="240" y="0" layer="0" colour="#A57D77" size="17.16">
    <point x="260.5" y="7.5" pressure="0.79"/>
    <point x="259.56" y="16.03" pressure="0.94"/>
    <point x="253.75" y="22.34" pressure="1.0"/>
    <point x="254.26" y="30.9" pressure="0.94"/>
    <point x="250.96" y="38.83" pressure="0.79"/>
  </stroke>
  <stroke id="9" atlas="0" sx="1187" sy="213" w="29" h="30" x="182" y="0" layer="0" colour="#6C4B33" size="17.16">
    <point x="193.5" y="18.5" pressure="0.85"/>
    <point x="198.96" y="11.88" pressure="1.0"/>
    <point x="197.23" y="3.48" pressure="0.85"/>
  </stroke>
  <stroke id="10" atlas="0" sx="1101" sy="117" w="40" h="48" x="29" y="192" layer="0" colour="#B89989" size="17.16">
    <point x="56.5" y="230.5" pressure="0.79"/>
    <point x="57.28" y="221.96" pressure="0.94"/>
    <point x="51.78" y="215.37" pressure="1.0"/>
    <point x="47.35" y="208.02" pressure="0.94"/>
    <point x="40.08" y="203.47" pressure="0.79"/>
  </stroke>
  <stroke id="11" atlas="0" sx="965" sy="117" w="46" h="48" x="28" y="141" layer="0" colour="#95674B" size="17.16">
    <point x="39.5" y="152.5" pressure="0.79"/>
    <point x="45.59" y="158.55" pressure="0.94"/>
    <point x="52.81" y="163.18" pressure="1.0"/>
    <point x="58.55" y="169.56" pressure="0.94"/>
    <point x="62.34" y="177.25" pressure="0.79"/>
  </stroke>
  <stroke id="12" atlas="0" sx="0" sy="169" w="41" h="43" x="55" y="197" layer="0" colour="#AD8C7B" size="17.16">
    <point x="84.5" y="235.5" pressure="0.79"/>
    <point x="78.44" y="229.43" pressure="0.94"/>
    <point x="74.69" y="221.71" pressure="1.0"/>
    <point x="73.21" y="213.26" pressure="0.94"/>
    <point x="66.08" y="208.48" pressure="0.79"/>
  </stroke>
  <stroke id="13" atlas="0" sx="353" sy="277" w="25" h="13" x="237" y="227" layer="0" colour="#C3A896" size="17.16">
    <point x="249.5" y="239.5" pressure="1.0"/>
  </stroke>
  <stroke id="14" atlas="0" sx="1788" sy="249" w="25" h="16" x="285" y="224" layer="0" colour="#654C42" size="17.16">
    <point x="297.5" y="236.5" pressure="1.0"/>
  </stroke>
  <stroke id="15" atlas="0" sx="534" sy="169" w="34" h="42" x="228" y="0" layer="0" colour="#9F796B" size="17.16">
    <point x="243.5" y="2.5" pressure="0.79"/>
    <point x="249.43" y="8.7" pressure="0.94"/>
    <point x="247.71" y="17.1" pressure="1.0"/>
    <point x="240.56" y="21.84" pressure="0.94"/>
    <point x="241.6" y="30.35" pressure="0.79"/>
  </stroke>
  <stroke id="16" atlas="0" sx="547" sy="117" w="45" h="49" x="157" y="0" layer="0" colour="#80604A" size="17.16">
    <point x="168.5" y="2.5" pressure="0.78"/>
    <point x="173.59" y="9.41" pressure="0.91"/>
    <point x="179.21" y="15.89" pressure="0.99"/>
    <point x="182.08" y="23.97" pressure="0.99"/>
    <point x="188.59" y="29.57" pressure="0.91"/>
    <point x="190.72" y="37.88" pressure="0.78"/>
  </stroke>
  <stroke id="17" atlas="0" sx="685" sy="213" w="55" h="31" x="265" y="129" layer="0" colour="#775D4D" size="17.16">
    <point x="317.5" y="142.5" pressure="0.78"/>
    <point x="309.19" y="144.65" pressure="0.91"/>
    <point x="301.25" y="147.9" pressure="0.99"/>
    <point x="293.41" y="144.41" pressure="0.99"/>
    <point x="284.96" y="142.93" pressure="0.91"/>
    <point x="276.69" y="140.64" pressure="0.78"/>
  </stroke>
  <stroke id="18" atlas="0" sx="81" sy="213" w="68" h="34" x="220" y="62" layer="0" colour="#A18D85" size="17.16">
    <point x="276.5" y="73.5" pressure="0.77"/>
    <point x="268.1" y="75.24" pressure="0.89"/>
    <point x="263.68" y="82.6" pressure="0.97"/>
    <point x="255.18" y="83.76" pressure="1.0"/>
    <point x="247.77" y="79.43" pressure="0.97"/>
    <point x="239.63" y="82.14" pressure="0.89"/>
    <point x="231.59" y="79.14" pressure="0.77"/>
  </stroke>
  <stroke id="19" atlas="0" sx="150" sy="213" w="52" h="34" x="219" y="206" layer="0" colour="#9E8571" size="17.16">
    <point x="259.5" y="217.5" pressure="0.79"/>
    <point x="252.13" y="221.89" pressure="0.94"/>
    <point x="244.66" y="226.12" pressure="1.0"/>
    <point x="237.4" y="230.69" pressure="0.94"/>
    <point x="229.95" y="234.94" pressure="0.79"/>
  </stroke>
  <stroke id="20" atlas="0" sx="621" sy="169" w="46" h="41" x="0" y="42" layer="0" colour="#916B4E" size="17.16">
    <point x="9.5" y="71.5" pressure="0.79"/>
    <point x="13.45" y="63.88" pressure="0.94"/>
    <point x="21.59" y="61.16" pressure="1.0"/>
    <point x="26.33" y="54.01" pressure="0.94"/>
    <point x="34.9" y="54.52" pressure="0.79"/>
  </stroke>
  <stroke id="21" atlas="0" sx="202" sy="117" w="37" h="51" x="229" y="29" layer="0" colour="#A17E62" size="17.16">
    <point x="243.5" y="40.5" pressure="0.79"/>
    <point x="242.25" y="48.99" pressure="0.94"/>
    <point x="242.1" y="57.57" pressure="1.0"/>
    <point x="249.41" y="62.06" pressure="0.94"/>
    <point x="255.08" y="68.5" pressure="0.79"/>
  </stroke>
  <stroke id="22" atlas="0" sx="1642" sy="117" w="59" h="44" x="222" y="114" layer="0" colour="#976B41" size="17.16">
    <point x="233.5" y="146.5" pressure="0.78"/>
    <point x="242.01" y="145.44" pressure="0.91"/>
    <point x="249.75" y="141.73" pressure="0.99"/>
    <point x="255.13" y="135.04" pressure="0.99"/>
    <point x="261.89" y="129.76" pressure="0.91"/>
    <point x="269.33" y="125.49" pressure="0.78"/>
  </stroke>
  <stroke id="23" atlas="0" sx="1807" sy="0" w="39" h="52" x="194" y="55" layer="0" colour="#B48A68" size="17.16">
    <point x="205.5" y="95.5" pressure="0.79"/>
    <point x="208.28" y="87.38" pressure="0.94"/>
    <point x="211.64" y="79.49" pressure="1.0"/>
    <point x="215.08" y="71.63" pressure="0.94"/>
    <point x="221.62" y="66.07" pressure="0.79"/>
  </stroke>
  <stroke id="24" atlas="0" sx="1916" sy="117" w="32" h="44" x="35" y="196" layer="0" colour="#BA9A8D" size="17.16">
    <point x="49.5" y="239.5" pressure="0.79"/>
    <point x="51.7" y="231.21" pressure="0.94"/>
    <point x="54.35" y="223.04" pressure="1.0"/>
    <point x="51.03" y="215.13" pressure="0.94"/>
    <point x="46.6" y="207.78" pressure="0.79"/>
  </stroke>
  <stroke id="25" atlas="0" sx="328" sy="249" w="15" h="25" x="305" y="169" layer="0" colour="#AC9792" size="17.16">
    <point x="317.5" y="181.5" pressure="1.0"/>
  </stroke>
  <stroke id="26" atlas="0" sx="714" sy="169" w="43" h="41" x="270" y="34" layer="0" colour="#7C5B59" size="17.16">
    <point x="281.5" y="51.5" pressure="0.79"/>
    <point x="288.29" y="46.26" pressure="0.94"/>
    <point x="296.78" y="47.48" pressure="1.0"/>
    <point x="300.91" y="55.01" pressure="0.94"/>
    <point x="301.48" y="63.57" pressure="0.79"/>
  </stroke>
  <stroke id="27" atlas="0" sx="884" sy="169" w="41" h="40" x="279" y="200" layer="0" colour="#866F63" size="17.16">
    <point x="296.5" y="211.5" pressure="0.79"/>
    <point x="291.16" y="218.21" pressure="0.94"/>
    <point x="296.91" y="224.58" pressure="1.0"/>
    <point x="304.53" y="228.52" pressure="0.94"/>
    <point x="311.6" y="233.39" pressure="0.79"/>
  </stroke>
  <stroke id="28" atlas="0" sx="668" sy="169" w="45" h="41" x="197" y="117" layer="0" colour="#6F512C" size="17.16">
    <point x="230.5" y="129.5" pressure="0.79"/>
    <point x="221.98" y="130.51" pressure="0.94"/>
    <point x="213.42" y="129.95" pressure="1.0"/>
    <point x="209.58" y="137.62" pressure="0.94"/>
    <point x="209.44" y="146.2" pressure="0.79"/>
  </stroke>
  <stroke id="29" atlas="0" sx="1634" sy="249" w="14" h="17" x="0" y="223" layer="0" colour="#96704E" size="17.16">
    <point x="1.5" y="235.5" pressure="1.0"/>
  </stroke>
  <stroke id="30" atlas="0" sx="1524" sy="249" w="25" h="17" x="3" y="0" layer="0" colour="#97735B" size="17.16">
    <point x="15.5" y="4.5" pressure="1.0"/>
  </stroke>
  <stroke id="31" atlas="0" sx="1116" sy="249" w="39" h="18" x="170" y="222" layer="0" colour="#997964" size="17.16">
    <point x="197.5" y="233.5" pressure="0.85"/>
    <point x="189.11" y="235.31" pressure="1.0"/>
    <point x="181.8" y="239.8" pressure="0.85"/>
  </stroke>
  <stroke id="32" atlas="0" sx="220" sy="0" w="44" h="93" x="136" y="58" layer="0" colour="#946136" size="17.16">
    <point x="153.5" y="69.5" pressure="0.75"/>
    <point x="147.86" y="75.96" pressure="0.84"/>
    <point x="151.34" y="83.81" pressure="0.91"/>
    <point x="153.51" y="92.11" pressure="0.97"/>
    <point x="154.95" y="100.56" pressure="1.0"/>
    <point x="156.16" y="109.06" pressure="1.0"/>
    <point x="157.45" y="117.54" pressure="0.97"/>
    <point x="159.24" y="125.93" pressure="0.91"/>
    <point x="163.31" y="133.48" pressure="0.84"/>
    <point x="168.51" y="140.31" pressure="0.75"/>
  </stroke>
  <stroke id="33" atlas="0" sx="593" sy="117" w="44" h="49" x="42" y="188" layer="0" colour="#AF8D7E" size="17.16">
    <point x="74.5" y="225.5" pressure="0.79"/>
    <point x="69.58" y="218.47" pressure="0.94"/>
    <point x="66.31" y="210.54" pressure="1.0"/>
    <point x="61.04" y="203.76" pressure="0.94"/>
    <point x="53.54" y="199.61" pressure="0.79"/>
  </stroke>
  <stroke id="34" atlas="0" sx="234" sy="169" w="47" h="42" x="45" y="12" layer="0" colour="#875E3F" size="17.16">
    <point x="80.5" y="29.5" pressure="0.79"/>
    <point x="74.02" y="23.88" pressure="0.94"/>
    <point x="68.07" y="30.06" pressure="1.0"/>
    <point x="63.17" y="37.1" pressure="0.94"/>
    <point x="56.5" y="42.5" pressure="0.79"/>
  </stroke>
  <stroke id="35" atlas="0" sx="1994" sy="249" w="25" h="15" x="26" y="225" layer="0" colour="#BA9B8E" size="17.16">
    <point x="38.5" y="237.5" pressure="1.0"/>
  </stroke>
  <stroke id="36" atlas="0" sx="42" sy="117" w="40" h="51" x="233" y="141" layer="0" colour="#997B5F" size="17.16">
    <point x="244.5" y="180.5" pressure="0.79"/>
    <point x="247.06" y="172.31" pressure="0.94"/>
    <point x="252.04" y="165.32" pressure="1.0"/>
    <point x="254.68" y="157.16" pressure="0.94"/>
    <point x="261.46" y="151.91" pressure="0.79"/>
  </stroke>
  <stroke id="37" atlas="0" sx="1214" sy="169" w="40" h="38" x="10" y="197" layer="0" colour="#BC9C8F" size="17.16">
    <point x="37.5" y="220.5" pressure="0.79"/>
    <point x="38.0" y="211.93" pressure="0.94"/>
    <point x="29.68" y="209.82" pressure="1.0"/>
    <point x="23.5" y="215.77" pressure="0.94"/>
    <point x="21.64" y="224.15" pressure="0.79"/>
  </stroke>
  <stroke id="38" atlas="0" sx="965" sy="0" w="67" h="64" x="24" y="51" layer="0" colour="#8B613F" size="17.16">
    <point x="35.5" y="64.5" pressure="0.74"/>
    <point x="43.89" y="62.71" pressure="0.82"/>
    <point x="52.47" y="62.82" pressure="0.9"/>
    <point x="60.94" y="64.17" pressure="0.95"/>
    <point x="69.29" y="66.17" pressure="0.99"/>
    <point x="74.83" y="72.72" pressure="1.0"/>
    <point x="68.78" y="78.81" pressure="0.99"/>
    <point x="63.52" y="85.59" pressure="0.95"/>
    <point x="66.37" y="93.68" pressure="0.9"/>
    <point x="71.4" y="100.64" pressure="0.82"/>
    <point x="79.43" y="103.64" pressure="0.74"/>
  </stroke>
  <stroke id="39" atlas="0" sx="727" sy="117" w="36" h="49" x="212" y="145" layer="0" colour="#936840" size="17.16">
    <point x="228.5" y="156.5" pressure="0.79"/>
    <point x="235.81" y="161.0" pressure="0.94"/>
    <point x="231.77" y="168.56" pressure="1.0"/>
    <point x="225.42" y="174.34" pressure="0.94"/>
    <point x="222.85" y="182.53" pressure="0.79"/>
  </stroke>
  <stroke id="40" atlas="0" sx="1519" sy="117" w="34" h="45" x="46" y="195" layer="0" colour="#B49384" size="17.16">
    <point x="68.5" y="237.5" pressure="0.79"/>
    <point x="67.68" y="228.96" pressure="0.94"/>
    <point x="65.94" y="220.56" pressure="1.0"/>
    <point x="63.2" y="212.43" pressure="0.94"/>
    <point x="57.43" y="206.08" pressure="0.79"/>
  </stroke>
  <stroke id="41" atlas="0" sx="349" sy="213" w="52" h="33" x="24" y="110" layer="0" colour="#AE856A" size="17.16">
    <point x="35.5" y="125.5" pressure="0.79"/>
    <point x="42.94" y="129.78" pressure="0.94"/>
    <point x="51.49" y="130.5" pressure="1.0"/>
    <point x="59.64" y="127.83" pressure="0.94"/>
    <point x="64.91" y="121.06" pressure="0.79"/>
  </stroke>
  <stroke id="42" atlas="0" sx="360" sy="249" w="36" h="24" x="76" y="0" layer="0" colour="#916A4E" size="17.16">
    <point x="87.5" y="12.5" pressure="0.85"/>
    <point x="94.26" y="7.22" pressure="1.0"/>
    <point x="100.76" y="1.61" pressure="0.85"/>
  </stroke>
  <stroke id="43" atlas="0" sx="1778" sy="0" w="28" h="53" x="292" y="179" layer="0" colour="#AB958D" size="17.16">
    <point x="317.5" y="190.5" pressure="0.79"/>
    <point x="317.26" y="199.08" pressure="0.94"/>
    <point x="312.6" y="206.28" pressure="1.0"/>
    <point x="307.65" y="213.29" pressure="0.94"/>
    <point x="303.24" y="220.65" pressure="0.79"/>
  </stroke>
  <stroke id="44" atlas="0" sx="457" sy="169" w="40" h="42" x="65" y="198" layer="0" colour="#A98776" size="17.16">
    <point x="93.5" y="236.5" pressure="0.79"/>
    <point x="92.37" y="227.99" pressure="0.94"/>
    <point x="86.29" y="221.94" pressure="1.0"/>
    <point x="78.96" y="217.49" pressure="0.94"/>
    <point x="76.33" y="209.32" pressure="0.79"/>
  </stroke>
  <stroke id="45" atlas="0" sx="1570" sy="213" w="46" h="28" x="90" y="0" layer="0" colour="#846044" size="17.16">
    <point x="124.5" y="14.5" pressure="0.81"/>
    <point x="116.06" y="16.04" pressure="0.98"/>
    <point x="109.06" y="11.07" pressure="0.98"/>
    <point x="101.23" y="7.58" pressure="0.81"/>
  </stroke>
  <stroke id="46" atlas="0" sx="1617" sy="213" w="46" h="28" x="274" y="16" layer="0" colour="#735645" size="17.16">
    <point x="319.5" y="32.5" pressure="0.79"/>
    <point x="310.92" y="32.3" pressure="0.94"/>
    <point x="302.42" y="31.18" pressure="1.0"/>
    <point x="293.94" y="29.86" pressure="0.94"/>
    <point x="285.69" y="27.48" pressure="0.79"/>
  </stroke>
  <stroke id="47" atlas="0" sx="1442" sy="0" w="28" h="56" x="181" y="73" layer="0" colour="#BA8A60" size="17.16">
    <point x="197.5" y="84.5" pressure="0.79"/>
    <point x="192.84" y="91.71" pressure="0.94"/>
    <point x="193.9" y="100.22" pressure="1.0"/>
    <point x="194.7" y="108.76" pressure="0.94"/>
    <point x="196.38" y="117.18" pressure="0.79"/>
  </stroke>
  <stroke id="48" atlas="0" sx="292" sy="249" w="17" h="25" x="0" y="208" layer="0" colour="#8D6548" size="17.16">
    <point x="4.5" y="220.5" pressure="1.0"/>
  </stroke>
  <stroke id="49" atlas="0" sx="1399" sy="0" w="22" h="57" x="298" y="162" layer="0" colour="#A18A84" size="17.16">
    <point x="309.5" y="173.5" pressure="0.79"/>
    <point x="310.77" y="181.99" pressure="0.94"/>
    <point x="312.18" y="190.45" pressure="1.0"/>
    <point x="312.89" y="199.0" pressure="0.94"/>
    <point x="310.36" y="207.2" pressure="0.79"/>
  </stroke>
  <stroke id="50" atlas="0" sx="1360" sy="117" w="36" h="46" x="153" y="172" layer="0" colour="#AA8876" size="17.16">
    <point x="167.5" y="206.5" pressure="0.79"/>
    <point x="175.98" y="205.18" pressure="0.94"/>
    <point x="175.2" y="196.64" pressure="1.0"/>
    <point x="170.41" y="189.52" pressure="0.94"/>
    <point x="164.17" y="183.63" pressure="0.79"/>
  </stroke>
  <stroke id="51" atlas="0" sx="1830" sy="213" w="43" h="27" x="216" y="213" layer="0" colour="#9E8573" size="17.16">
    <point x="247.5" y="224.5" pressure="0.81"/>
    <point x="240.16" y="228.95" pressure="0.98"/>
    <point x="232.7" y="233.19" pressure="0.98"/>
    <point x="227.03" y="239.62" pressure="0.81"/>
  </stroke>
  <stroke id="52" atlas="0" sx="313" sy="117" w="32" h="51" x="133" y="15" layer="0" colour="#9A704E" size="17.16">
    <point x="145.5" y="54.5" pressure="0.79"/>
    <point x="145.88" y="45.93" pressure="0.94"/>
    <point x="145.64" y="37.35" pressure="1.0"/>
    <point x="145.44" y="28.77" pressure="0.94"/>
    <point x="153.61" y="26.14" pressure="0.79"/>
  </stroke>
  <stroke id="53" atlas="0" sx="1949" sy="117" w="49" h="43" x="165" y="16" layer="0" colour="#7D5A3F" size="17.16">
    <point x="202.5" y="27.5" pressure="0.78"/>
    <point x="196.94" y="34.03" pressure="0.91"/>
    <point x="195.7" y="42.52" pressure="0.99"/>
    <point x="188.31" y="46.88" pressure="0.99"/>
    <point x="180.62" y="43.07" pressure="0.91"/>
    <point x="176.53" y="35.53" pressure="0.78"/>
  </stroke>
  <stroke id="54" atlas="0" sx="1184" sy="117" w="39" h="47" x="0" y="107" layer="0" colour="#865432" size="17.16">
    <point x="27.5" y="139.5" pressure="0.79"/>
    <point x="19.18" y="141.6" pressure="0.94"/>
    <point x="15.07" y="134.07" pressure="1.0"/>
    <point x="11.16" y="126.43" pressure="0.94"/>
    <point x="8.11" y="118.41" pressure="0.79"/>
  </stroke>
  <stroke id="55" atlas="0" sx="906" sy="117" w="31" h="49" x="139" y="0" layer="0" colour="#896549" size="17.16">
    <point x="150.5" y="37.5" pressure="0.79"/>
    <point x="154.35" y="29.83" pressure="0.94"/>
    <point x="156.42" y="21.51" pressure="1.0"/>
    <point x="157.61" y="13.01" pressure="0.94"/>
    <point x="154.57" y="4.99" pressure="0.79"/>
  </stroke>
  <stroke id="56" atlas="0" sx="1697" sy="249" w="31" h="16" x="155" y="224" layer="0" colour="#906A5C" size="17.16">
    <point x="174.5" y="235.5" pressure="0.91"/>
    <point x="166.36" y="238.22" pressure="0.91"/>
  </stroke>
  <stroke id="57" atlas="0" sx="930" sy="213" w="62" h="30" x="258" y="116" layer="0" colour="#856750" size="17.16">
    <point x="269.5" y="131.5" pressure="0.77"/>
    <point x="277.66" y="134.16" pressure="0.89"/>
    <point x="286.22" y="133.64" pressure="0.97"/>
    <point x="293.45" y="129.02" pressure="1.0"/>
    <point x="301.95" y="127.87" pressure="0.97"/>
    <point x="310.33" y="129.74" pressure="0.89"/>
    <point x="318.75" y="131.37" pressure="0.77"/>
  </stroke>
  <stroke id="58" atlas="0" sx="83" sy="117" w="39" h="51" x="192" y="16" layer="0" colour="#7A5639" size="17.16">
    <point x="219.5" y="27.5" pressure="0.79"/>
    <point x="214.96" y="34.78" pressure="0.94"/>
    <point x="207.48" y="38.98" pressure="1.0"/>
    <point x="204.19" y="46.9" pressure="0.94"/>
    <point x="204.31" y="55.48" pressure="0.79"/>
  </stroke>
  <stroke id="59" atlas="0" sx="1439" sy="169" w="48" h="37" x="156" y="196" layer="0" colour="#5F3627" size="17.16">
    <point x="192.5" y="207.5" pressure="0.79"/>
    <point x="188.32" y="215.0" pressure="0.94"/>
    <point x="181.7" y="220.44" pressure="1.0"/>
    <point x="174.36" y="215.99" pressure="0.94"/>
    <point x="167.8" y="221.53" pressure="0.79"/>
  </stroke>
  <stroke id="60" atlas="0" sx="670" sy="213" w="14" h="32" x="0" y="74" layer="0" colour="#835F46" size="17.16">
    <point x="2.5" y="94.5" pressure="0.91"/>
    <point x="0.18" y="86.24" pressure="0.91"/>
  </stroke>
  <stroke id="61" atlas="0" sx="42" sy="169" w="40" h="43" x="183" y="53" layer="0" colour="#B98E6B" size="17.16">
    <point x="205.5" y="84.5" pressure="0.79"/>
    <point x="210.96" y="77.89" pressure="0.94"/>
    <point x="208.79" y="69.59" pressure="1.0"/>
    <point x="201.34" y="65.32" pressure="0.94"/>
    <point x="194.36" y="70.31" pressure="0.79"/>
  </stroke>
  <stroke id="62" atlas="0" sx="993" sy="213" w="56" h="30" x="264" y="91" layer="0" colour="#AA908C" size="17.16">
    <point x="308.5" y="109.5" pressure="0.79"/>
    <point x="300.11" y="107.68" pressure="0.94"/>
    <point x="291.83" y="105.46" pressure="1.0"/>
    <point x="283.66" y="102.84" pressure="0.94"/>
    <point x="275.08" y="102.82" pressure="0.79"/>
  </stroke>
  <stroke id="63" atlas="0" sx="1500" sy="0" w="46" h="55" x="48" y="165" layer="0" colour="#8E5E43" size="17.16">
    <point x="59.5" y="176.5" pressure="0.78"/>
    <point x="66.99" y="180.68" pressure="0.91"/>
    <point x="71.88" y="187.73" pressure="0.99"/>
    <point x="78.92" y="192.64" pressure="0.99"/>
    <point x="82.51" y="200.43" pressure="0.91"/>
    <point x="79.6" y="208.5" pressure="0.78"/>
  </stroke>
  <stroke id="64" atlas="0" sx="1708" sy="0" w="35" h="53" x="168" y="119" layer="0" colour="#B07F4F" size="17.16">
    <point x="183.5" y="130.5" pressure="0.79"/>
    <point x="179.6" y="138.14" pressure="0.94"/>
    <point x="181.9" y="146.41" pressure="1.0"/>
    <point x="187.81" y="152.63" pressure="0.94"/>
    <point x="191.79" y="160.23" pressure="0.79"/>
  </stroke>
  <stroke id="65" atlas="0" sx="346" sy="117" w="32" h="51" x="181" y="27" layer="0" colour="#7E5A3F" size="17.16">
    <point x="199.5" y="38.5" pressure="0.79"/>
    <point x="200.48" y="47.02" pressure="0.94"/>
    <point x="192.79" y="50.83" pressure="1.0"/>
    <point x="196.28" y="58.67" pressure="0.94"/>
    <point x="193.53" y="66.8" pressure="0.79"/>
  </stroke>
  <stroke id="66" atlas="0" sx="1881" sy="117" w="34" h="44" x="99" y="196" layer="0" colour="#9F7B69" size="17.16">
    <point x="121.5" y="239.5" pressure="0.79"/>
    <point x="120.18" y="231.02" pressure="0.94"/>
    <point x="117.84" y="222.77" pressure="1.0"/>
    <point x="112.72" y="215.88" pressure="0.94"/>
    <point x="110.16" y="207.69" pressure="0.79"/>
  </stroke>
  <stroke id="67" atlas="0" sx="938" sy="117" w="26" h="49" x="0" y="24" layer="0" colour="#7C5437" size="17.16">
    <point x="14.5" y="35.5" pressure="0.79"/>
    <point x="6.24" y="37.83" pressure="0.94"/>
    <point x="7.89" y="46.25" pressure="1.0"/>
    <point x="9.17" y="54.73" pressure="0.94"/>
    <point x="13.72" y="62.01" pressure="0.79"/>
  </stroke>
  <stroke id="68" atlas="0" sx="455" sy="117" w="33" h="50" x="89" y="149" layer="0" colour="#B99170" size="17.16">
    <point x="100.5" y="187.5" pressure="0.79"/>
    <point x="108.46" y="184.31" pressure="0.94"/>
    <point x="109.12" y="175.75" pressure="1.0"/>
    <point x="106.53" y="167.57" pressure="0.94"/>
    <point x="101.89" y="160.36" pressure="0.79"/>
  </stroke>
  <stroke id="69" atlas="0" sx="785" sy="0" w="36" h="70" x="154" y="61" layer="0" colour="#AB7E59" size="17.16">
    <point x="178.5" y="119.5" pressure="0.77"/>
    <point x="177.55" y="110.97" pressure="0.89"/>
    <point x="173.63" y="103.34" pressure="0.97"/>
    <point x="169.65" y="95.74" pressure="1.0"/>
    <point x="167.18" y="87.52" pressure="0.97"/>
    <point x="165.56" y="79.1" pressure="0.89"/>
    <point x="170.4" y="72.01" pressure="0.77"/>
  </stroke>
  <stroke id="70" atlas="0" sx="1245" sy="249" w="25" h="18" x="66" y="0" layer="0" colour="#9D745C" size="17.16">
    <point x="78.5" y="5.5" pressure="1.0"/>
  </stroke>
  <stroke id="71" atlas="0" sx="1554" sy="117" w="26" h="45" x="0" y="195" layer="0" colour="#9C7B6C" size="17.16">
    <point x="13.5" y="206.5" pressure="0.81"/>
    <point x="13.65" y="215.08" pressure="0.98"/>
    <point x="11.9" y="223.48" pressure="0.98"/>
    <point x="10.91" y="232.0" pressure="0.81"/>
  </stroke>
  <stroke id="72" atlas="0" sx="916" sy="0" w="48" h="66" x="34" y="85" layer="0" colour="#895837" size="17.16">
    <point x="45.5" y="139.5" pressure="0.76"/>
    <point x="48.32" y="131.4" pressure="0.87"/>
    <point x="56.72" y="129.64" pressure="0.95"/>
    <point x="64.14" y="125.34" pressure="0.99"/>
    <point x="69.77" y="118.86" pressure="0.99"/>
    <point x="65.87" y="111.22" pressure="0.95"/>
    <point x="60.33" y="104.67" pressure="0.87"/>
    <point x="62.82" y="96.46" pressure="0.76"/>
  </stroke>
  <stroke id="73" atlas="0" sx="1443" sy="117" w="37" h="45" x="218" y="86" layer="0" colour="#2E251C" size="17.16">
    <point x="229.5" y="103.5" pressure="0.79"/>
    <point x="235.77" y="97.64" pressure="0.94"/>
    <point x="242.61" y="102.82" pressure="1.0"/>
    <point x="240.21" y="111.05" pressure="0.94"/>
    <point x="237.54" y="119.21" pressure="0.79"/>
  </stroke>
  <stroke id="74" atlas="0" sx="1049" sy="169" w="37" h="39" x="283" y="77" layer="0" colour="#66514A" size="17.16">
    <point x="319.5" y="88.5" pressure="0.79"/>
    <point x="314.86" y="95.72" pressure="0.94"/>
    <point x="310.65" y="103.19" pressure="1.0"/>
    <point x="302.15" y="102.0" pressure="0.94"/>
    <point x="294.08" y="99.08" pressure="0.79"/>
  </stroke>
  <stroke id="75" atlas="0" sx="741" sy="213" w="55" h="31" x="253" y="89" layer="0" colour="#A9918C" size="17.16">
    <point x="296.5" y="106.5" pressure="0.79"/>
    <point x="288.31" y="103.93" pressure="0.94"/>
    <point x="280.14" y="101.31" pressure="1.0"/>
    <point x="271.88" y="103.62" pressure="0.94"/>
    <point x="264.63" y="108.21" pressure="0.79"/>
  </stroke>
  <stroke id="76" atlas="0" sx="1142" sy="117" w="41" h="47" x="0" y="85" layer="0" colour="#946D4F" size="17.16">
    <point x="8.5" y="120.5" pressure="0.79"/>
    <point x="10.16" y="112.08" pressure="0.94"/>
    <point x="14.42" y="104.64" pressure="1.0"/>
    <point x="22.12" y="100.84" pressure="0.94"/>
    <point x="29.65" y="96.73" pressure="0.79"/>
  </stroke>
  <stroke id="77" atlas="0" sx="1350" sy="0" w="48" h="57" x="4" y="132" layer="0" colour="#9A7158" size="17.16">
    <point x="40.5" y="177.5" pressure="0.78"/>
    <point x="37.51" y="169.46" pressure="0.91"/>
    <point x="30.88" y="164.02" pressure="0.99"/>
    <point x="24.63" y="158.14" pressure="0.99"/>
    <point x="19.95" y="150.94" pressure="0.91"/>
    <point x="15.49" y="143.61" pressure="0.78"/>
  </stroke>
  <stroke id="78" atlas="0" sx="310" sy="249" w="17" h="25" x="303" y="66" layer="0" colour="#6C574F" size="17.16">
    <point x="315.5" y="78.5" pressure="1.0"/>
  </stroke>
  <stroke id="79" atlas="0" sx="1845" sy="117" w="35" h="44" x="67" y="161" layer="0" colour="#B18972" size="17.16">
    <point x="90.5" y="172.5" pressure="0.79"/>
    <point x="81.94" y="173.05" pressure="0.94"/>
    <point x="78.88" y="181.06" pressure="1.0"/>
    <point x="83.97" y="187.97" pressure="0.94"/>
    <point x="90.2" y="193.86" pressure="0.79"/>
  </stroke>
  <stroke id="80" atlas="0" sx="509" sy="213" w="51" h="32" x="245" y="100" layer="0" colour="#C1AAA5" size="17.16">
    <point x="284.5" y="112.5" pressure="0.79"/>
    <point x="280.19" y="119.92" pressure="0.94"/>
    <point x="271.95" y="117.55" pressure="1.0"/>
    <point x="263.67" y="115.29" pressure="0.94"/>
    <point x="255.96" y="111.53" pressure="0.79"/>
  </stroke>
  <stroke id="81" atlas="0" sx="1058" sy="117" w="42" h="48" x="142" y="6" layer="0" colour="#8D684C" size="17.16">
    <point x="172.5" y="42.5" pressure="0.79"/>
    <point x="168.65" y="34.83" pressure="0.94"/>
    <point x="162.3" y="29.06" pressure="1.0"/>
    <point x="154.32" y="25.91" pressure="0.94"/>
    <point x="154.87" y="17.35" pressure="0.79"/>
  </stroke>
  <stroke id="82" atlas="0" sx="1388" sy="169" w="50" h="37" x="261" y="164" layer="0" colour="#B6A2A3" size="17.16">
    <point x="272.5" y="175.5" pressure="0.79"/>
    <point x="278.67" y="181.46" pressure="0.94"/>
    <point x="285.83" y="186.2" pressure="1.0"/>
    <point x="293.8" y="189.37" pressure="0.94"/>
    <point x="299.2" y="182.7" pressure="0.79"/>
  </stroke>
  <stroke id="83" atlas="0" sx="1803" sy="117" w="41" h="44" x="82" y="109" layer="0" colour="#90633E" size="17.16">
    <point x="93.5" y="120.5" pressure="0.79"/>
    <point x="93.49" y="129.08" pressure="0.94"/>
    <point x="95.21" y="137.49" pressure="1.0"/>
    <point x="103.76" y="138.27" pressure="0.94"/>
    <point x="111.56" y="141.83" pressure="0.79"/>
  </stroke>
  <stroke id="84" atlas="0" sx="1918" sy="0" w="33" h="52" x="237" y="144" layer="0" colour="#8D7057" size="17.16">
    <point x="256.5" y="184.5" pressure="0.79"/>
    <point x="257.36" y="175.96" pressure="0.94"/>
    <point x="249.99" y="171.57" pressure="1.0"/>
    <point x="250.16" y="162.99" pressure="0.94"/>
    <point x="254.22" y="155.43" pressure="0.79"/>
  </stroke>
  <stroke id="85" atlas="0" sx="1434" sy="249" w="30" h="17" x="290" y="0" layer="0" colour="#3D271A" size="17.16">
    <point x="318.5" y="4.5" pressure="0.85"/>
    <point x="309.92" y="4.42" pressure="1.0"/>
    <point x="301.73" y="1.87" pressure="0.85"/>
  </stroke>
  <stroke id="86" atlas="0" sx="372" sy="169" w="42" h="42" x="267" y="61" layer="0" colour="#A99888" size="17.16">
    <point x="278.5" y="84.5" pressure="0.79"/>
    <point x="284.26" y="90.86" pressure="0.94"/>
    <point x="292.45" y="88.31" pressure="1.0"/>
    <point x="296.54" y="80.77" pressure="0.94"/>
    <point x="297.39" y="72.23" pressure="0.79"/>
  </stroke>
  <stroke id="87" atlas="0" sx="498" sy="169" w="35" h="42" x="217" y="0" layer="0" colour="#987250" size="17.16">
    <point x="228.5" y="2.5" pressure="0.79"/>
    <point x="234.6" y="8.53" pressure="0.94"/>
    <point x="239.82" y="15.35" pressure="1.0"/>
    <point x="235.43" y="22.72" pressure="0.94"/>
    <point x="238.45" y="30.75" pressure="0.79"/>
  </stroke>
  <stroke id="88" atlas="0" sx="1256" sy="0" w="57" h="59" x="208" y="181" layer="0" colour="#A0826C" size="17.16">
    <point x="240.5" y="200.5" pressure="0.75"/>
    <point x="244.49" y="192.9" pressure="0.85"/>
    <point x="252.56" y="195.81" pressure="0.93"/>
    <point x="250.45" y="204.13" pressure="0.98"/>
    <point x="243.3" y="208.87" pressure="1.0"/>
    <point x="240.71" y="217.05" pressure="0.98"/>
    <point x="232.53" y="219.66" pressure="0.93"/>
    <point x="224.57" y="222.85" pressure="0.85"/>
    <point x="219.18" y="229.53" pressure="0.75"/>
  </stroke>
  <stroke id="89" atlas="0" sx="1547" sy="0" w="35" h="55" x="124" y="107" layer="0" colour="#89572C" size="17.16">
    <point x="147.5" y="150.5" pressure="0.79"/>
    <point x="145.78" y="142.09" pressure="0.94"/>
    <point x="142.04" y="134.37" pressure="1.0"/>
    <point x="138.07" y="126.76" pressure="0.94"/>
    <point x="135.22" y="118.67" pressure="0.79"/>
  </stroke>
  <stroke id="90" atlas="0" sx="1481" sy="117" w="37" h="45" x="274" y="150" layer="0" colour="#BAA6A4" size="17.16">
    <point x="285.5" y="181.5" pressure="0.79"/>
    <point x="293.93" y="183.12" pressure="0.94"/>
    <point x="298.16" y="175.66" pressure="1.0"/>
    <point x="298.68" y="167.1" pressure="0.94"/>
    <point x="292.24" y="161.43" pressure="0.79"/>
  </stroke>
  <stroke id="91" atlas="0" sx="1107" sy="213" w="45" h="30" x="275" y="5" layer="0" colour="#674738" size="17.16">
    <point x="315.5" y="21.5" pressure="0.79"/>
    <point x="306.94" y="20.88" pressure="0.94"/>
    <point x="298.4" y="20.05" pressure="1.0"/>
    <point x="290.55" y="16.6" pressure="0.94"/>
    <point x="286.28" y="24.05" pressure="0.79"/>
  </stroke>
  <stroke id="92" atlas="0" sx="278" sy="117" w="34" h="51" x="170" y="81" layer="0" colour="#9A7559" size="17.16">
    <point x="181.5" y="92.5" pressure="0.79"/>
    <point x="189.72" y="94.97" pressure="0.94"/>
    <point x="191.17" y="103.42" pressure="1.0"/>
    <point x="191.8" y="111.98" pressure="0.94"/>
    <point x="192.88" y="120.49" pressure="0.79"/>
  </stroke>
  <stroke id="93" atlas="0" sx="1488" sy="169" w="47" h="37" x="66" y="197" layer="0" colour="#A47F6D" size="17.16">
    <point x="101.5" y="222.5" pressure="0.79"/>
    <point x="97.0" y="215.2" pressure="0.94"/>
    <point x="89.36" y="219.11" pressure="1.0"/>
    <point x="81.52" y="215.65" pressure="0.94"/>
    <point x="77.52" y="208.05" pressure="0.79"/>
  </stroke>
  <stroke id="94" atlas="0" sx="1617" sy="0" w="31" h="55" x="206" y="33" layer="0" colour="#AE8463" size="17.16">
    <point x="224.5" y="76.5" pressure="0.79"/>
    <point x="224.6" y="67.92" pressure="0.94"/>
    <point x="221.75" y="59.83" pressure="1.0"/>
    <point x="217.91" y="52.15" pressure="0.94"/>
    <point x="221.85" y="44.53" pressure="0.79"/>
  </stroke>
  <stroke id="95" atlas="0" sx="1255" sy="169" w="24" h="38" x="0" y="121" layer="0" colour="#916949" size="17.16">
    <point x="6.5" y="132.5" pressure="0.85"/>
    <point x="11.31" y="139.61" pressure="1.0"/>
    <point x="6.84" y="146.94" pressure="0.85"/>
  </stroke>
  <stroke id="96" atlas="0" sx="0" sy="0" w="63" h="116" x="177" y="76" layer="0" colour="#B67A3E" size="17.16">
    <point x="188.5" y="151.5" pressure="0.73"/>
    <point x="192.18" y="159.25" pressure="0.78"/>
    <point x="194.46" y="167.52" pressure="0.83"/>
    <point x="197.57" y="175.52" pressure="0.88"/>
    <point x="205.02" y="179.77" pressure="0.92"/>
    <point x="212.5" y="175.56" pressure="0.96"/>
    <point x="214.93" y="167.33" pressure="0.98"/>
    <point x="212.8" y="159.01" pressure="0.99"/>
    <point x="215.02" y="150.73" pressure="1.0"/>
    <point x="214.2" y="142.19" pressure="0.99"/>
    <point x="212.0" y="133.89" pressure="0.98"/>
    <point x="215.4" y="126.02" pressure="0.96"/>
    <point x="218.72" y="118.11" pressure="0.92"/>
    <point x="218.54" y="109.53" pressure="0.88"/>
    <point x="219.13" y="100.97" pressure="0.83"/>
    <point x="223.24" y="93.44" pressure="0.78"/>
    <point x="229.15" y="87.21" pressure="0.73"/>
  </stroke>
  <stroke id="97" atlas="0" sx="183" sy="169" w="50" h="42" x="0" y="58" layer="0" colour="#835B3E" size="17.16">
    <point x="11.5" y="88.5" pressure="0.79"/>
    <point x="19.84" y="86.47" pressure="0.94"/>
    <point x="26.25" y="80.77" pressure="1.0"/>
    <point x="33.21" y="75.75" pressure="0.94"/>
    <point x="39.12" y="69.54" pressure="0.79"/>
  </stroke>
  <stroke id="98" atlas="0" sx="1170" sy="169" w="43" h="38" x="240" y="23" layer="0" colour="#A16D58" size="17.16">
    <point x="271.5" y="38.5" pressure="0.79"/>
    <point x="265.37" y="44.51" pressure="0.94"/>
    <point x="258.14" y="49.12" pressure="1.0"/>
    <point x="252.09" y="43.04" pressure="0.94"/>
    <point x="252.49" y="34.47" pressure="0.79"/>
  </stroke>
  <stroke id="99" atlas="0" sx="1333" sy="169" w="54" h="37" x="65" y="116" layer="0" colour="#916440" size="17.16">
    <point x="76.5" y="127.5" pressure="0.79"/>
    <point x="84.01" y="131.65" pressure="0.94"/>
    <point x="91.69" y="135.47" pressure="1.0"/>
    <point x="99.02" y="139.93" pressure="0.94"/>
    <point x="107.34" y="142.02" pressure="0.79"/>
  </stroke>
  <stroke id="100" atlas="0" sx="424" sy="0" w="123" h="82" x="191" y="143" layer="0" colour="#846D66" size="17.16">
    <point x="302.5" y="158.5" pressure="0.73"/>
    <point x="293.98" y="159.51" pressure="0.78"/>
    <point x="286.0" y="156.37" pressure="0.83"/>
    <point x="277.54" y="157.83" pressure="0.88"/>
    <point x="268.97" y="158.1" pressure="0.92"/>
    <point x="260.94" y="155.08" pressure="0.96"/>
    <point x="252.37" y="155.64" pressure="0.98"/>
    <point x="246.19" y="161.58" pressure="0.99"/>
    <point x="242.28" y="169.22" pressure="1.0"/>
    <point x="234.6" y="173.04" pressure="0.99"/>
    <point x="229.25" y="179.76" pressure="0.98"/>
    <point x="230.82" y="188.19" pressure="0.96"/>
    <point x="227.35" y="196.04" pressure="0.92"/>
    <point x="222.28" y="202.96" pressure="0.88"/>
    <point x="213.7" y="202.73" pressure="0.83"/>
    <point x="209.78" y="210.35" pressure="0.78"/>
    <point x="202.05" y="214.08" pressure="0.73"/>
  </stroke>
  <stroke id="101" atlas="0" sx="1974" sy="169" w="52" h="35" x="107" y="102" layer="0" colour="#64341A" size="17.16">
    <point x="147.5" y="125.5" pressure="0.79"/>
    <point x="139.51" y="122.37" pressure="0.94"/>
    <point x="133.64" y="116.11" pressure="1.0"/>
    <point x="125.36" y="113.87" pressure="0.94"/>
    <point x="118.44" y="118.93" pressure="0.79"/>
  </stroke>
  <stroke id="102" atlas="0" sx="1753" sy="117" w="49" h="44" x="163" y="161" layer="0" colour="#763D15" size="17.16">
    <point x="174.5" y="172.5" pressure="0.79"/>
    <point x="179.29" y="179.62" pressure="0.94"/>
    <point x="185.81" y="185.19" pressure="1.0"/>
    <point x="192.6" y="190.44" pressure="0.94"/>
    <point x="200.52" y="193.73" pressure="0.79"/>
  </stroke>
  <stroke id="103" atlas="0" sx="1513" sy="213" w="56" h="28" x="15" y="43" layer="0" colour="#9B724F" size="17.16">
    <point x="26.5" y="54.5" pressure="0.79"/>
    <point x="35.06" y="55.01" pressure="0.94"/>
    <point x="43.33" y="57.33" pressure="1.0"/>
    <point x="51.77" y="58.85" pressure="0.94"/>
    <point x="59.25" y="54.64" pressure="0.79"/>
  </stroke>
  <stroke id="104" atlas="0" sx="344" sy="249" w="15" h="25" x="305" y="203" layer="0" colour="#BAA49D" size="17.16">
    <point x="317.5" y="215.5" pressure="1.0"/>
  </stroke>
  <stroke id="105" atlas="0" sx="638" sy="0" w="59" h="73" x="212" y="86" layer="0" colour="#875B38" size="17.16">
    <point x="258.5" y="97.5" pressure="0.75"/>
    <point x="258.91" y="106.07" pressure="0.85"/>
    <point x="253.71" y="112.9" pressure="0.93"/>
    <point x="250.97" y="121.03" pressure="0.98"/>
    <point x="247.8" y="129.0" pressure="1.0"/>
    <point x="241.71" y="135.05" pressure="0.98"/>
    <point x="233.78" y="138.32" pressure="0.93"/>
    <point x="225.34" y="139.86" pressure="0.85"/>
    <point x="223.54" y="148.25" pressure="0.75"/>
  </stroke>
  <stroke id="106" atlas="0" sx="1317" sy="117" w="42" h="46" x="54" y="48" layer="0" colour="#A77E5B" size="17.16">
    <point x="84.5" y="59.5" pressure="0.79"/>
    <point x="76.26" y="61.88" pressure="0.94"/>
    <point x="72.95" y="69.8" pressure="1.0"/>
    <point x="73.24" y="78.38" pressure="0.94"/>
    <point x="65.62" y="82.32" pressure="0.79"/>
  </stroke>
  <stroke id="107" atlas="0" sx="1397" sy="117" w="45" h="45" x="119" y="56" layer="0" colour="#8E684B" size="17.16">
    <point x="130.5" y="67.5" pressure="0.79"/>
    <point x="138.14" y="71.4" pressure="0.94"/>
    <point x="144.89" y="76.7" pressure="1.0"/>
    <point x="152.08" y="81.38" pressure="0.94"/>
    <point x="151.17" y="89.91" pressure="0.79"/>
  </stroke>
  <stroke id="108" atlas="0" sx="1814" sy="249" w="25" h="16" x="53" y="0" layer="0" colour="#AA8573" size="17.16">
    <point x="65.5" y="3.5" pressure="1.0"/>
  </stroke>
  <stroke id="109" atlas="0" sx="129" sy="0" w="90" h="97" x="48" y="143" layer="0" colour="#9C7764" size="17.16">
    <point x="126.5" y="230.5" pressure="0.73"/>
    <point x="120.97" y="223.94" pressure="0.78"/>
    <point x="116.28" y="216.75" pressure="0.83"/>
    <point x="111.07" y="209.94" pressure="0.88"/>
    <point x="111.55" y="201.37" pressure="0.92"/>
    <point x="116.03" y="194.05" pressure="0.96"/>
    <point x="121.49" y="187.44" pressure="0.98"/>
    <point x="118.07" y="179.57" pressure="0.99"/>
    <point x="112.16" y="173.34" pressure="1.0"/>
    <point x="115.83" y="165.59" pressure="0.99"/>
    <point x="110.52" y="158.85" pressure="0.98"/>
    <point x="101.94" y="158.73" pressure="0.96"/>
    <point x="93.36" y="158.74" pressure="0.92"/>
    <point x="85.03" y="156.68" pressure="0.88"/>
    <point x="76.67" y="154.73" pressure="0.83"/>
    <point x="68.1" y="155.06" pressure="0.78"/>
    <point x="59.52" y="154.81" pressure="0.73"/>
  </stroke>
  <stroke id="110" atlas="0" sx="130" sy="169" w="52" h="42" x="119" y="151" layer="0" colour="#9F6B3A" size="17.16">
    <point x="130.5" y="171.5" pressure="0.78"/>
    <point x="135.34" y="164.41" pressure="0.91"/>
    <point x="143.84" y="163.28" pressure="0.99"/>
    <point x="151.43" y="167.29" pressure="0.99"/>
    <point x="156.56" y="174.17" pressure="0.91"/>
    <point x="160.01" y="182.02" pressure="0.78"/>
  </stroke>
  <stroke id="111" atlas="0" sx="64" sy="0" w="64" h="108" x="129" y="129" layer="0" colour="#886050" size="17.16">
    <point x="147.5" y="225.5" pressure="0.73"/>
    <point x="140.31" y="220.82" pressure="0.78"/>
    <point x="144.65" y="213.42" pressure="0.83"/>
    <point x="152.79" y="216.12" pressure="0.88"/>
    <point x="161.37" y="216.1" pressure="0.92"/>
    <point x="169.92" y="215.37" pressure="0.96"/>
    <point x="178.39" y="213.99" pressure="0.98"/>
    <point x="180.69" y="205.72" pressure="0.99"/>
    <point x="179.34" y="197.25" pressure="1.0"/>
    <point x="174.71" y="190.03" pressure="0.99"/>
    <point x="169.17" y="183.47" pressure="0.98"/>
    <point x="165.04" y="175.95" pressure="0.96"/>
    <point x="166.92" y="167.58" pressure="0.92"/>
    <point x="166.06" y="159.05" pressure="0.88"/>
    <point x="172.3" y="153.15" pressure="0.83"/>
    <point x="167.04" y="146.38" pressure="0.78"/>
    <point x="160.84" y="140.45" pressure="0.73"/>
  </stroke>
  <stroke id="112" atlas="0" sx="1238" sy="213" w="55" h="29" x="31" y="130" layer="0" colour="#895634" size="17.16">
    <point x="74.5" y="141.5" pressure="0.79"/>
    <point x="67.45" y="146.39" pressure="0.94"/>
    <point x="58.88" y="146.83" pressure="1.0"/>
    <point x="50.36" y="145.83" pressure="0.94"/>
    <point x="42.21" y="143.14" pressure="0.79"/>
  </stroke>
  <stroke id="113" atlas="0" sx="1874" sy="213" w="32" h="27" x="274" y="0" layer="0" colour="#956A60" size="17.16">
    <point x="285.5" y="15.5" pressure="0.85"/>
    <point x="290.52" y="8.54" pressure="1.0"/>
    <point x="294.19" y="0.79" pressure="0.85"/>
  </stroke>
  <stroke id="114" atlas="0" sx="926" sy="169" w="39" h="40" x="208" y="94" layer="0" colour="#3B321F" size="17.16">
    <point x="235.5" y="112.5" pressure="0.79"/>
    <point x="231.45" y="120.06" pressure="0.94"/>
    <point x="223.04" y="121.79" pressure="1.0"/>
    <point x="220.94" y="113.47" pressure="0.94"/>
    <point x="219.24" y="105.07" pressure="0.79"/>
  </stroke>
  <stroke id="115" atlas="0" sx="1126" sy="0" w="50" h="61" x="97" y="104" layer="0" colour="#8E613E" size="17.16">
    <point x="108.5" y="145.5" pressure="0.75"/>
    <point x="111.84" y="153.4" pressure="0.84"/>
    <point x="120.23" y="151.65" pressure="0.91"/>
    <point x="121.19" y="143.12" pressure="0.97"/>
    <point x="123.26" y="134.79" pressure="1.0"/>
    <point x="131.71" y="136.31" pressure="1.0"/>
    <point x="134.39" y="128.16" pressure="0.97"/>
    <point x="134.6" y="119.58" pressure="0.91"/>
    <point x="126.3" y="117.4" pressure="0.84"/>
    <point x="118.1" y="114.88" pressure="0.75"/>
  </stroke>
  <stroke id="116" atlas="0" sx="638" sy="117" w="44" h="49" x="70" y="169" layer="0" colour="#AB8673" size="17.16">
    <point x="81.5" y="180.5" pressure="0.79"/>
    <point x="86.54" y="187.44" pressure="0.94"/>
    <point x="91.96" y="194.09" pressure="1.0"/>
    <point x="96.34" y="201.47" pressure="0.94"/>
    <point x="103.06" y="206.81" pressure="0.79"/>
  </stroke>
  <stroke id="117" atlas="0" sx="764" sy="117" w="35" h="49" x="243" y="70" layer="0" colour="#AA876B" size="17.16">
    <point x="257.5" y="81.5" pressure="0.79"/>
    <point x="255.15" y="89.75" pressure="0.94"/>
    <point x="261.75" y="95.24" pressure="1.0"/>
    <point x="265.73" y="102.84" pressure="0.94"/>
    <point x="258.35" y="107.2" pressure="0.79"/>
  </stroke>
  <stroke id="118" atlas="0" sx="265" sy="0" w="84" h="88" x="161" y="0" layer="0" colour="#63452C" size="17.16">
    <point x="202.5" y="7.5" pressure="0.73"/>
    <point x="211.08" y="7.74" pressure="0.78"/>
    <point x="216.93" y="14.01" pressure="0.83"/>
    <point x="223.49" y="19.55" pressure="0.88"/>
    <point x="230.74" y="24.13" pressure="0.92"/>
    <point x="233.21" y="32.35" pressure="0.96"/>
    <point x="229.33" y="40.0" pressure="0.98"/>
    <point x="222.97" y="45.76" pressure="0.99"/>
    <point x="214.48" y="44.53" pressure="1.0"/>
    <point x="209.09" y="51.2" pressure="0.99"/>
    <point x="200.63" y="52.65" pressure="0.98"/>
    <point x="194.38" y="58.52" pressure="0.96"/>
    <point x="187.56" y="63.73" pressure="0.92"/>
    <point x="181.03" y="58.17" pressure="0.88"/>
    <point x="172.78" y="60.54" pressure="0.83"/>
    <point x="174.31" y="68.99" pressure="0.78"/>
    <point x="177.4" y="76.99" pressure="0.73"/>
  </stroke>
  <stroke id="119" atlas="0" sx="966" sy="169" w="30" h="40" x="290" y="200" layer="0" colour="#AD978D" size="17.16">
    <point x="308.5" y="211.5" pressure="0.81"/>
    <point x="303.68" y="218.6" pressure="0.98"/>
    <point x="302.83" y="227.14" pressure="0.98"/>
    <point x="310.15" y="231.61" pressure="0.81"/>
  </stroke>
  <stroke id="120" atlas="0" sx="1700" sy="169" w="52" h="36" x="185" y="166" layer="0" colour="#7E3B1F" size="17.16">
    <point x="196.5" y="187.5" pressure="0.79"/>
    <point x="204.97" y="188.85" pressure="0.94"/>
    <point x="213.46" y="190.09" pressure="1.0"/>
    <point x="219.65" y="184.15" pressure="0.94"/>
    <point x="225.21" y="177.61" pressure="0.79"/>
  </stroke>
  <stroke id="121" atlas="0" sx="865" sy="0" w="50" h="66" x="93" y="14" layer="0" colour="#846045" size="17.16">
    <point x="131.5" y="25.5" pressure="0.76"/>
    <point x="128.22" y="33.43" pressure="0.87"/>
    <point x="126.45" y="41.82" pressure="0.95"/>
    <point x="128.62" y="50.12" pressure="0.99"/>
    <point x="126.26" y="58.37" pressure="0.99"/>
    <point x="117.93" y="60.46" pressure="0.95"/>
    <point x="112.92" y="67.42" pressure="0.87"/>
    <point x="104.4" y="68.42" pressure="0.76"/>
  </stroke>
  <stroke id="122" atlas="0" sx="415" sy="169" w="41" h="42" x="262" y="0" layer="0" colour="#A06B56" size="17.16">
    <point x="273.5" y="30.5" pressure="0.79"/>
    <point x="281.87" y="28.63" pressure="0.94"/>
    <point x="282.48" y="20.07" pressure="1.0"/>
    <point x="287.4" y="13.04" pressure="0.94"/>
    <point x="292.09" y="5.86" pressure="0.79"/>
  </stroke>
  <stroke id="123" atlas="0" sx="871" sy="117" w="34" h="49" x="116" y="171" layer="0" colour="#9A6840" size="17.16">
    <point x="127.5" y="208.5" pressure="0.79"/>
    <point x="134.51" y="203.55" pressure="0.94"/>
    <point x="137.82" y="195.63" pressure="1.0"/>
    <point x="133.2" y="188.4" pressure="0.94"/>
    <point x="127.06" y="182.41" pressure="0.79"/>
  </stroke>
  <stroke id="124" atlas="0" sx="1649" sy="0" w="24" h="55" x="0" y="168" layer="0" colour="#917162" size="17.16">
    <point x="2.5" y="179.5" pressure="0.79"/>
    <point x="5.55" y="187.52" pressure="0.94"/>
    <point x="8.91" y="195.41" pressure="1.0"/>
    <point x="11.83" y="203.48" pressure="0.94"/>
    <point x="13.14" y="211.96" pressure="0.79"/>
  </stroke>
  <stroke id="125" atlas="0" sx="1674" sy="0" w="33" h="54" x="174" y="123" layer="0" colour="#B98450" size="17.16">
    <point x="190.5" y="134.5" pressure="0.79"/>
    <point x="185.9" y="141.74" pressure="0.94"/>
    <point x="190.09" y="149.23" pressure="1.0"/>
    <point x="192.91" y="157.33" pressure="0.94"/>
    <point x="195.33" y="165.56" pressure="0.79"/>
  </stroke>
  <stroke id="126" atlas="0" sx="1120" sy="169" w="49" h="38" x="69" y="202" layer="0" colour="#A37E6C" size="17.16">
    <point x="106.5" y="228.5" pressure="0.79"/>
    <point x="101.05" y="221.87" pressure="0.94"/>
    <point x="95.82" y="215.07" pressure="1.0"/>
    <point x="87.75" y="217.97" pressure="0.94"/>
    <point x="80.45" y="213.45" pressure="0.79"/>
  </stroke>
  <stroke id="127" atlas="0" sx="1314" sy="0" w="35" h="58" x="129" y="0" layer="0" colour="#8E6545" size="17.16">
    <point x="148.5" y="46.5" pressure="0.77"/>
    <point x="148.55" y="37.92" pressure="0.89"/>
    <point x="151.21" y="29.76" pressure="0.97"/>
    <point x="151.75" y="21.2" pressure="1.0"/>
    <point x="146.98" y="14.06" pressure="0.97"/>
    <point x="140.78" y="8.14" pressure="0.89"/>
    <point x="144.22" y="0.28" pressure="0.77"/>
  </stroke>
  <stroke id="128" atlas="0" sx="1772" sy="213" w="57" h="27" x="38" y="133" layer="0" colour="#8D5D3B" size="17.16">
    <point x="83.5" y="145.5" pressure="0.79"/>
    <point x="74.92" y="145.32" pressure="0.94"/>
    <point x="66.68" y="147.69" pressure="1.0"/>
    <point x="58.1" y="147.4" pressure="0.94"/>
    <point x="49.6" y="146.23" pressure="0.79"/>
  </stroke>
  <stroke id="129" atlas="0" sx="0" sy="117" w="41" h="51" x="222" y="32" layer="0" colour="#A48163" size="17.16">
    <point x="251.5" y="71.5" pressure="0.79"/>
    <point x="247.46" y="63.93" pressure="0.94"/>
    <point x="242.68" y="56.81" pressure="1.0"/>
    <point x="235.98" y="51.44" pressure="0.94"/>
    <point x="233.15" y="43.35" pressure="0.79"/>
  </stroke>
  <stroke id="130" atlas="0" sx="454" sy="213" w="54" h="32" x="85" y="145" layer="0" colour="#A07148" size="17.16">
    <point x="127.5" y="161.5" pressure="0.79"/>
    <point x="119.67" y="165.01" pressure="0.94"/>
    <point x="113.76" y="158.79" pressure="1.0"/>
    <point x="105.35" y="157.11" pressure="0.94"/>
    <point x="96.8" y="157.82" pressure="0.79"/>
  </stroke>
  <stroke id="131" atlas="0" sx="698" sy="0" w="86" h="72" x="39" y="0" layer="0" colour="#957052" size="17.16">
    <point x="50.5" y="60.5" pressure="0.74"/>
    <point x="59.08" y="60.76" pressure="0.81"/>
    <point x="67.25" y="58.15" pressure="0.87"/>
    <point x="71.9" y="50.94" pressure="0.92"/>
    <point x="77.94" y="44.85" pressure="0.97"/>
    <point x="85.24" y="40.33" pressure="0.99"/>
    <point x="93.77" y="41.22" pressure="1.0"/>
    <point x="95.74" y="32.87" pressure="0.99"/>
    <point x="100.14" y="25.51" pressure="0.97"/>
    <point x="108.71" y="25.04" pressure="0.92"/>
    <point x="113.73" y="18.08" pressure="0.87"/>
    <point x="109.03" y="10.9" pressure="0.81"/>
    <point x="102.05" y="5.91" pressure="0.74"/>
  </stroke>
  <stroke id="132" atlas="0" sx="569" sy="169" w="51" h="41" x="7" y="108" layer="0" colour="#8B5F42" size="17.16">
    <point x="18.5" y="119.5" pressure="0.79"/>
    <point x="26.08" y="123.52" pressure="0.94"/>
    <point x="31.83" y="129.89" pressure="1.0"/>
    <point x="38.51" y="135.28" pressure="0.94"/>
    <point x="46.65" y="137.96" pressure="0.79"/>
  </stroke>
  <stroke id="133" atlas="0" sx="895" sy="249" w="27" h="20" x="10" y="220" layer="0" colour="#B39281" size="17.16">
    <point x="21.5" y="231.5" pressure="0.91"/>
    <point x="25.05" y="239.31" pressure="0.91"/>
  </stroke>
  <stroke id="134" atlas="0" sx="1952" sy="0" w="33" h="52" x="127" y="66" layer="0" colour="#41291E" size="17.16">
    <point x="142.5" y="106.5" pressure="0.79"/>
    <point x="148.14" y="100.03" pressure="0.94"/>
    <point x="146.62" y="91.59" pressure="1.0"/>
    <point x="143.68" y="83.53" pressure="0.94"/>
    <point x="137.92" y="77.17" pressure="0.79"/>
  </stroke>
  <stroke id="135" atlas="0" sx="512" sy="249" w="42" h="23" x="195" y="217" layer="0" colour="#96755D" size="17.16">
    <point x="206.5" y="237.5" pressure="0.81"/>
    <point x="209.51" y="229.47" pressure="0.98"/>
    <point x="217.98" y="230.84" pressure="0.98"/>
    <point x="225.12" y="235.6" pressure="0.81"/>
  </stroke>
  <stroke id="136" atlas="0" sx="1012" sy="117" w="45" h="48" x="38" y="151" layer="0" colour="#8E5F44" size="17.16">
    <point x="49.5" y="162.5" pressure="0.79"/>
    <point x="55.52" y="168.61" pressure="0.94"/>
    <point x="58.97" y="176.47" pressure="1.0"/>
    <point x="66.67" y="180.24" pressure="0.94"/>
    <point x="71.57" y="187.28" pressure="0.79"/>
  </stroke>
  <stroke id="137" atlas="0" sx="203" sy="213" w="47" h="34" x="73" y="29" layer="0" colour="#855834" size="17.16">
    <point x="108.5" y="40.5" pressure="0.79"/>
    <point x="106.04" y="48.72" pressure="0.94"/>
    <point x="97.7" y="50.75" pressure="1.0"/>
    <point x="89.35" y="48.79" pressure="0.94"/>
    <point x="83.98" y="42.1" pressure="0.79"/>
  </stroke>
  <stroke id="138" atlas="0" sx="42" sy="213" w="38" h="35" x="4" y="0" layer="0" colour="#785135" size="17.16">
    <point x="16.5" y="23.5" pressure="0.81"/>
    <point x="16.81" y="14.93" pressure="0.98"/>
    <point x="24.41" y="10.95" pressure="0.98"/>
    <point x="30.53" y="4.93" pressure="0.81"/>
  </stroke>
  <stroke id="139" atlas="0" sx="834" sy="169" w="49" h="40" x="27" y="158" layer="0" colour="#8D5D42" size="17.16">
    <point x="64.5" y="184.5" pressure="0.79"/>
    <point x="56.15" y="186.45" pressure="0.94"/>
    <point x="48.83" y="181.97" pressure="1.0"/>
    <point x="41.81" y="177.04" pressure="0.94"/>
    <point x="38.37" y="169.18" pressure="0.79"/>
  </stroke>
  <stroke id="140" atlas="0" sx="402" sy="213" w="51" h="33" x="116" y="207" layer="0" colour="#916C5E" size="17.16">
    <point x="155.5" y="237.5" pressure="0.79"/>
    <point x="148.95" y="231.96" pressure="0.94"/>
    <point x="140.82" y="229.22" pressure="1.0"/>
    <point x="133.73" y="224.39" pressure="0.94"/>
    <point x="127.5" y="218.49" pressure="0.79"/>
  </stroke>
  <stroke id="141" atlas="0" sx="1573" sy="249" w="21" h="17" x="299" y="223" layer="0" colour="#A08B86" size="17.16">
    <point x="311.5" y="235.5" pressure="1.0"/>
  </stroke>
  <stroke id="142" atlas="0" sx="1536" sy="169" w="43" h="37" x="244" y="144" layer="0" colour="#AC9898" size="17.16">
    <point x="275.5" y="166.5" pressure="0.79"/>
    <point x="266.95" y="167.22" pressure="0.94"/>
    <point x="258.41" y="168.01" pressure="1.0"/>
    <point x="256.89" y="159.56" pressure="0.94"/>
    <point x="264.22" y="155.1" pressure="0.79"/>
  </stroke>
  <stroke id="143" atlas="0" sx="163" sy="117" w="38" h="51" x="188" y="85" layer="0" colour="#AB7C50" size="17.16">
    <point x="201.5" y="124.5" pressure="0.79"/>
    <point x="200.07" y="116.04" pressure="0.94"/>
    <point x="206.53" y="110.39" pressure="1.0"/>
    <point x="212.95" y="104.7" pressure="0.94"/>
    <point x="214.98" y="96.37" pressure="0.79"/>
  </stroke>
  <stroke id="144" atlas="0" sx="282" sy="169" w="45" h="42" x="19" y="102" layer="0" colour="#B79077" size="17.16">
    <point x="35.5" y="113.5" pressure="0.79"/>
    <point x="31.29" y="120.98" pressure="0.94"/>
    <point x="36.22" y="128.0" pressure="1.0"/>
    <point x="43.94" y="131.74" pressure="0.94"/>
    <point x="52.51" y="132.2" pressure="0.79"/>
  </stroke>
  <stroke id="145" atlas="0" sx="350" sy="0" w="73" h="85" x="0" y="148" layer="0" colour="#B79687" size="17.16">
    <point x="61.5" y="221.5" pressure="0.74"/>
    <point x="57.99" y="213.67" pressure="0.81"/>
    <point x="53.45" y="206.39" pressure="0.88"/>
    <point x="45.88" y="202.35" pressure="0.94"/>
    <point x="38.0" y="198.96" pressure="0.98"/>
    <point x="30.79" y="194.32" pressure="1.0"/>
    <point x="24.35" y="188.64" pressure="1.0"/>
    <point x="15.99" y="186.73" pressure="0.98"/>
    <point x="14.86" y="178.22" pressure="0.94"/>
    <point x="14.88" y="169.64" pressure="0.88"/>
    <point x="6.63" y="167.29" pressure="0.81"/>
    <point x="3.72" y="159.22" pressure="0.74"/>
  </stroke>
  <stroke id="146" atlas="0" sx="1744" sy="0" w="33" h="53" x="108" y="178" layer="0" colour="#946B52" size="17.16">
    <point x="129.5" y="219.5" pressure="0.79"/>
    <point x="123.91" y="212.99" pressure="0.94"/>
    <point x="120.09" y="205.31" pressure="1.0"/>
    <point x="125.03" y="198.29" pressure="0.94"/>
    <point x="125.58" y="189.73" pressure="0.79"/>
  </stroke>
  <stroke id="147" atlas="0" sx="997" sy="169" w="51" h="39" x="77" y="119" layer="0" colour="#916440" size="17.16">
    <point x="88.5" y="130.5" pressure="0.79"/>
    <point x="93.8" y="137.24" pressure="0.94"/>
    <point x="102.33" y="138.24" pressure="1.0"/>
    <point x="110.37" y="141.23" pressure="0.94"/>
    <point x="116.71" y="147.0" pressure="0.79"/>
  </stroke>
  <stroke id="148" atlas="0" sx="1208" sy="0" w="47" h="60" x="8" y="0" layer="0" colour="#906053" size="17.16">
    <point x="43.5" y="4.5" pressure="0.77"/>
    <point x="39.79" y="12.23" pressure="0.89"/>
    <point x="36.88" y="20.31" pressure="0.97"/>
    <point x="32.61" y="27.75" pressure="1.0"/>
    <point x="26.68" y="33.95" pressure="0.97"/>
    <point x="21.54" y="40.82" pressure="0.89"/>
    <point x="19.69" y="49.2" pressure="0.77"/>
  </stroke>
  <stroke id="149" atlas="0" sx="683" sy="117" w="43" h="49" x="73" y="76" layer="0" colour="#8B663C" size="17.16">
    <point x="104.5" y="113.5" pressure="0.79"/>
    <point x="97.7" y="108.26" pressure="0.94"/>
    <point x="90.73" y="103.27" pressure="1.0"/>
    <point x="87.41" y="95.36" pressure="0.94"/>
    <point x="84.58" y="87.26" pressure="0.79"/>
  </stroke>
  <stroke id="150" atlas="0" sx="1851" sy="169" w="43" h="36" x="76" y="204" layer="0" colour="#A47F6E" size="17.16">
    <point x="107.5" y="238.5" pressure="0.79"/>
    <point x="105.5" y="230.16" pressure="0.94"/>
    <point x="100.58" y="223.12" pressure="1.0"/>
    <point x="95.9" y="215.94" pressure="0.94"/>
    <point x="87.82" y="218.83" pressure="0.79"/>
  </stroke>
  <stroke id="151" atlas="0" sx="251" sy="213" w="44" h="34" x="145" y="186" layer="0" colour="#B98F74" size="17.16">
    <point x="156.5" y="199.5" pressure="0.79"/>
    <point x="160.23" y="207.22" pressure="0.94"/>
    <point x="168.8" y="207.67" pressure="1.0"/>
    <point x="177.22" y="206.03" pressure="0.94"/>
    <point x="176.57" y="197.47" pressure="0.79"/>
  </stroke>
  <stroke id="152" atlas="0" sx="0" sy="213" w="41" h="35" x="229" y="80" layer="0" colour="#795834" size="17.16">
    <point x="249.5" y="103.5" pressure="0.79"/>
    <point x="241.4" y="100.67" pressure="0.94"/>
    <point x="243.41" y="92.33" pressure="1.0"/>
    <point x="251.98" y="92.85" pressure="0.94"/>
    <point x="259.08" y="97.66" pressure="0.79"/>
  </stroke>
  <stroke id="153" atlas="0" sx="1422" sy="0" w="19" h="57" x="301" y="152" layer="0" colour="#AE9690" size="17.16">
    <point x="315.5" y="163.5" pressure="0.79"/>
    <point x="313.0" y="171.71" pressure="0.94"/>
    <point x="313.65" y="180.26" pressure="1.0"/>
    <point x="315.06" y="188.73" pressure="0.94"/>
    <point x="316.08" y="197.25" pressure="0.79"/>
  </stroke>
  <stroke id="154" atlas="0" sx="240" sy="117" w="37" h="51" x="97" y="116" layer="0" colour="#996B42" size="17.16">
    <point x="108.5" y="127.5" pressure="0.79"/>
    <point x="114.68" y="133.45" pressure="0.94"/>
    <point x="121.39" y="138.8" pressure="1.0"/>
    <point x="120.26" y="147.3" pressure="0.94"/>
    <point x="120.57" y="155.88" pressure="0.79"/>
  </stroke>
  <stroke id="155" atlas="0" sx="1224" sy="117" w="46" h="46" x="54" y="188" layer="0" colour="#A78473" size="17.16">
    <point x="88.5" y="222.5" pressure="0.79"/>
    <point x="81.42" y="217.66" pressure="0.94"/>
    <point x="77.22" y="210.17" pressure="1.0"/>
    <point x="69.65" y="206.14" pressure="0.94"/>
    <point x="64.88" y="199.01" pressure="0.79"/>
  </stroke>
  <stroke id="156" atlas="0" sx="1804" sy="169" w="46" h="36" x="97" y="0" layer="0" colour="#7F5A3D" size="17.16">
    <point x="129.5" y="3.5" pressure="0.79"/>
    <point x="130.55" y="12.02" pressure="0.94"/>
    <point x="123.4" y="16.75" pressure="1.0"/>
    <point x="115.48" y="20.06" pressure="0.94"/>
    <point x="108.4" y="24.9" pressure="0.79"/>
  </stroke>
  <stroke id="157" atlas="0" sx="1583" sy="0" w="33" h="55" x="141" y="37" layer="0" colour="#996D4A" size="17.16">
    <point x="162.5" y="48.5" pressure="0.79"/>
    <point x="160.74" y="56.9" pressure="0.94"/>
    <point x="158.32" y="65.13" pressure="1.0"/>
    <point x="156.28" y="73.46" pressure="0.94"/>
    <point x="152.1" y="80.95" pressure="0.79"/>
  </stroke>
  <stroke id="158" atlas="0" sx="1271" sy="117" w="45" h="46" x="170" y="151" layer="0" colour="#9C5E25" size="17.16">
    <point x="181.5" y="162.5" pressure="0.79"/>
    <point x="184.62" y="170.49" pressure="0.94"/>
    <point x="188.68" y="178.05" pressure="1.0"/>
    <point x="195.82" y="182.81" pressure="0.94"/>
    <point x="203.77" y="186.03" pressure="0.79"/>
  </stroke>
  <stroke id="159" atlas="0" sx="1753" sy="169" w="50" h="36" x="240" y="187" layer="0" colour="#947963" size="17.16">
    <point x="251.5" y="202.5" pressure="0.79"/>
    <point x="259.33" y="199.0" pressure="0.94"/>
    <point x="265.65" y="204.8" pressure="1.0"/>
    <point x="271.59" y="210.99" pressure="0.94"/>
    <point x="279.09" y="206.82" pressure="0.79"/>
  </stroke>
  <stroke id="160" atlas="0" sx="1986" sy="0" w="51" h="51" x="269" y="4" layer="0" colour="#7C6355" size="17.16">
    <point x="319.5" y="43.5" pressure="0.76"/>
    <point x="310.92" y="43.35" pressure="0.87"/>
    <point x="302.45" y="41.97" pressure="0.95"/>
    <point x="294.03" y="40.35" pressure="0.99"/>
    <point x="285.54" y="39.11" pressure="0.99"/>
    <point x="283.54" y="30.77" pressure="0.95"/>
    <point x="280.9" y="22.61" pressure="0.87"/>
    <point x="285.56" y="15.4" pressure="0.76"/>
  </stroke>
  <stroke id="161" atlas="0" sx="379" sy="117" w="37" h="50" x="28" y="81" layer="0" colour="#AB846A" size="17.16">
    <point x="53.5" y="119.5" pressure="0.79"/>
    <point x="51.89" y="111.07" pressure="0.94"/>
    <point x="49.43" y="102.85" pressure="1.0"/>
    <point x="48.0" y="94.39" pressure="0.94"/>
    <point x="39.66" y="92.38" pressure="0.79"/>
  </stroke>
  <stroke id="162" atlas="0" sx="123" sy="117" w="39" h="51" x="123" y="129" layer="0" colour="#A86C33" size="17.16">
    <point x="150.5" y="168.5" pressure="0.79"/>
    <point x="145.49" y="161.54" pressure="0.94"/>
    <point x="138.1" y="157.17" pressure="1.0"/>
    <point x="134.79" y="149.26" pressure="0.94"/>
    <point x="135.83" y="140.74" pressure="0.79"/>
  </stroke>
  <stroke id="163" atlas="0" sx="1344" sy="213" w="47" h="29" x="273" y="98" layer="0" colour="#BDA5A2" size="17.16">
    <point x="317.5" y="115.5" pressure="0.79"/>
    <point x="308.97" y="114.61" pressure="0.94"/>
    <point x="300.6" y="112.72" pressure="1.0"/>
    <point x="292.27" y="110.64" pressure="0.94"/>
    <point x="283.88" y="108.84" pressure="0.79"/>
  </stroke>
  <stroke id="164" atlas="0" sx="800" sy="117" w="35" h="49" x="58" y="152" layer="0" colour="#AB816B" size="17.16">
    <point x="79.5" y="163.5" pressure="0.79"/>
    <point x="72.57" y="168.56" pressure="0.94"/>
    <point x="69.87" y="176.7" pressure="1.0"/>
    <point x="75.61" y="183.08" pressure="0.94"/>
    <point x="81.37" y="189.44" pressure="0.79"/>
  </stroke>
  <stroke id="165" atlas="0" sx="548" sy="0" w="76" h="82" x="244" y="0" layer="0" colour="#836D63" size="17.16">
    <point x="316.5" y="60.5" pressure="0.73"/>
    <point x="308.01" y="59.28" pressure="0.79"/>
    <point x="305.12" y="67.35" pressure="0.85"/>
    <point x="296.98" y="70.05" pressure="0.9"/>
    <point x="291.43" y="63.51" pressure="0.94"/>
    <point x="282.9" y="64.41" pressure="0.97"/>
    <point x="274.41" y="63.17" pressure="0.99"/>
    <point x="266.19" y="60.71" pressure="1.0"/>
    <point x="264.58" y="52.28" pressure="0.99"/>
    <point x="260.99" y="44.48" pressure="0.97"/>
    <point x="256.03" y="37.48" pressure="0.94"/>
    <point x="258.73" y="29.34" pressure="0.9"/>
    <point x="260.83" y="21.02" pressure="0.85"/>
    <point x="265.59" y="13.88" pressure="0.79"/>
    <point x="271.42" y="7.59" pressure="0.73"/>
  </stroke>
  <stroke id="166" atlas="0" sx="880" sy="213" w="33" h="31" x="283" y="0" layer="0" colour="#654637" size="17.16">
    <point x="304.5" y="19.5" pressure="0.81"/>
    <point x="295.98" y="18.5" pressure="0.98"/>
    <point x="295.04" y="9.97" pressure="0.98"/>
    <point x="298.32" y="2.05" pressure="0.81"/>
  </stroke>
  <stroke id="167" atlas="0" sx="328" sy="169" w="43" h="42" x="12" y="196" layer="0" colour="#BD9D8F" size="17.16">
    <point x="43.5" y="226.5" pressure="0.79"/>
    <point x="38.8" y="219.32" pressure="0.94"/>
    <point x="38.94" y="210.74" pressure="1.0"/>
    <point x="30.73" y="208.24" pressure="0.94"/>
    <point x="23.15" y="212.25" pressure="0.79"/>
  </stroke>
  <stroke id="168" atlas="0" sx="1883" sy="0" w="34" h="52" x="213" y="52" layer="0" colour="#987150" size="17.16">
    <point x="234.5" y="63.5" pressure="0.79"/>
    <point x="234.91" y="72.07" pressure="0.94"/>
    <point x="233.8" y="80.58" pressure="1.0"/>
    <point x="231.52" y="88.85" pressure="0.94"/>
    <point x="223.91" y="92.8" pressure="0.79"/>
  </stroke>
  <stroke id="169" atlas="0" sx="1033" sy="0" w="72" h="62" x="71" y="59" layer="0" colour="#362712" size="17.16">
    <point x="128.5" y="78.5" pressure="0.73"/>
    <point x="132.08" y="86.3" pressure="0.78"/>
    <point x="124.85" y="90.92" pressure="0.83"/>
    <point x="124.39" y="99.49" pressure="0.88"/>
    <point x="118.74" y="105.94" pressure="0.92"/>
    <point x="110.17" y="106.26" pressure="0.96"/>
    <point x="105.33" y="99.17" pressure="0.98"/>
    <point x="102.59" y="91.04" pressure="0.99"/>
    <point x="106.8" y="83.57" pressure="1.0"/>
    <point x="106.71" y="74.99" pressure="0.99"/>
    <point x="98.69" y="71.92" pressure="0.98"/>
    <point x="90.14" y="71.29" pressure="0.96"/>
    <point x="82.83" y="75.78" pressure="0.92"/>
    <point x="83.1" y="84.36" pressure="0.88"/>
    <point x="84.44" y="92.83" pressure="0.83"/>
    <point x="86.1" y="101.25" pressure="0.78"/>
    <point x="83.86" y="109.53" pressure="0.73"/>
  </stroke>
  <stroke id="170" atlas="0" sx="1392" sy="213" w="43" h="29" x="55" y="0" layer="0" colour="#9B745A" size="17.16">
    <point x="66.5" y="17.5" pressure="0.81"/>
    <point x="73.56" y="12.63" pressure="0.98"/>
    <point x="79.94" y="6.89" pressure="0.98"/>
    <point x="86.54" y="1.4" pressure="0.81"/>
  </stroke>
  <stroke id="171" atlas="0" sx="1050" sy="213" w="56" h="30" x="262" y="105" layer="0" colour="#B09587" size="17.16">
    <point x="273.5" y="116.5" pressure="0.79"/>
    <point x="280.99" y="120.69" pressure="0.94"/>
    <point x="289.3" y="122.8" pressure="1.0"/>
    <point x="297.88" y="122.8" pressure="0.94"/>
    <point x="306.4" y="123.88" pressure="0.79"/>
  </stroke>
  <stroke id="172" atlas="0" sx="797" sy="213" w="41" h="31" x="250" y="209" layer="0" colour="#C1A798" size="17.16">
    <point x="262.5" y="238.5" pressure="0.78"/>
    <point x="261.66" y="229.96" pressure="0.91"/>
    <point x="268.22" y="224.43" pressure="0.99"/>
    <point x="276.24" y="221.39" pressure="0.99"/>
    <point x="279.63" y="229.28" pressure="0.91"/>
    <point x="277.16" y="237.49" pressure="0.78"/>
  </stroke>
  <stroke id="173" atlas="0" sx="1471" sy="0" w="28" h="56" x="128" y="168" layer="0" colour="#A46E3B" size="17.16">
    <point x="144.5" y="179.5" pressure="0.79"/>
    <point x="144.39" y="188.08" pressure="0.94"/>
    <point x="141.29" y="196.08" pressure="1.0"/>
    <point x="140.8" y="204.65" pressure="0.94"/>
    <point x="139.17" y="213.07" pressure="0.79"/>
  </stroke>
  <stroke id="174" atlas="0" sx="822" sy="0" w="42" h="67" x="26" y="0" layer="0" colour="#AD8875" size="17.16">
    <point x="54.5" y="8.5" pressure="0.75"/>
    <point x="56.49" y="16.85" pressure="0.85"/>
    <point x="48.31" y="19.41" pressure="0.93"/>
    <point x="40.66" y="23.3" pressure="0.98"/>
    <point x="38.06" y="31.48" pressure="1.0"/>
    <point x="44.71" y="36.9" pressure="0.98"/>
    <point x="47.43" y="45.04" pressure="0.93"/>
    <point x="55.82" y="46.82" pressure="0.85"/>
    <point x="56.2" y="55.4" pressure="0.75"/>
  </stroke>
  <stroke id="175" atlas="0" sx="175" sy="249" w="20" h="26" x="105" y="31" layer="1" colour="#845B3C" size="8.58">
    <point x="118.5" y="50.5" pressure="0.79"/>
    <point x="115.9" y="47.09" pressure="0.94"/>
    <point x="112.32" y="44.72" pressure="1.0"/>
    <point x="112.24" y="40.43" pressure="0.94"/>
    <point x="115.39" y="37.52" pressure="0.79"/>
  </stroke>
  <stroke id="176" atlas="0" sx="1308" sy="277" w="13" h="7" x="124" y="233" layer="1" colour="#9F7A68" size="8.58">
    <point x="130.5" y="239.5" pressure="1.0"/>
  </stroke>
  <stroke id="177" atlas="0" sx="489" sy="249" w="22" h="24" x="88" y="136" layer="1" colour="#7C4C2A" size="8.58">
    <point x="94.5" y="148.5" pressure="0.78"/>
    <point x="95.41" y="144.31" pressure="0.91"/>
    <point x="99.58" y="143.29" pressure="0.99"/>
    <point x="103.39" y="145.27" pressure="0.99"/>
    <point x="102.78" y="149.52" pressure="0.91"/>
    <point x="101.08" y="153.45" pressure="0.78"/>
  </stroke>
  <stroke id="178" atlas="0" sx="1932" sy="213" w="23" h="27" x="154" y="94" layer="1" colour="#BF977A" size="8.58">
    <point x="165.5" y="112.5" pressure="0.76"/>
    <point x="162.9" y="109.09" pressure="0.87"/>
    <point x="160.93" y="105.28" pressure="0.95"/>
    <point x="162.44" y="101.26" pressure="0.99"/>
    <point x="166.51" y="102.62" pressure="0.99"/>
    <point x="168.05" y="106.63" pressure="0.95"/>
    <point x="169.55" y="110.65" pressure="0.87"/>
    <point x="170.38" y="114.86" pressure="0.76"/>
  </stroke>
  <stroke id="179" atlas="0" sx="431" sy="249" w="32" h="24" x="72" y="102" layer="1" colour="#895C38" size="8.58">
    <point x="78.5" y="118.5" pressure="0.76"/>
    <point x="82.75" y="119.09" pressure="0.87"/>
    <point x="85.17" y="115.55" pressure="0.95"/>
    <point x="84.08" y="111.4" pressure="0.99"/>
    <point x="87.57" y="108.91" pressure="0.99"/>
    <point x="90.9" y="111.62" pressure="0.95"/>
    <point x="94.32" y="114.21" pressure="0.87"/>
    <point x="97.3" y="117.29" pressure="0.76"/>
  </stroke>
  <stroke id="180" atlas="0" sx="1465" sy="249" w="29" h="17" x="139" y="219" layer="1" colour="#865C4E" size="8.58">
    <point x="161.5" y="229.5" pressure="0.79"/>
    <point x="157.35" y="228.41" pressure="0.94"/>
    <point x="153.16" y="227.5" pressure="1.0"/>
    <point x="149.0" y="226.46" pressure="0.94"/>
    <point x="144.95" y="225.02" pressure="0.79"/>
  </stroke>
  <stroke id="181" atlas="0" sx="1615" sy="249" w="18" h="17" x="302" y="75" layer="1" colour="#5B4843" size="8.58">
    <point x="308.5" y="85.5" pressure="0.81"/>
    <point x="311.91" y="82.89" pressure="0.98"/>
    <point x="316.08" y="81.9" pressure="0.98"/>
    <point x="319.38" y="84.64" pressure="0.81"/>
  </stroke>
  <stroke id="182" atlas="0" sx="945" sy="249" w="19" h="20" x="0" y="144" layer="1" colour="#9F7B61" size="8.58">
    <point x="12.5" y="157.5" pressure="0.81"/>
    <point x="8.89" y="155.18" pressure="0.98"/>
    <point x="4.95" y="153.48" pressure="0.98"/>
    <point x="1.49" y="150.94" pressure="0.81"/>
  </stroke>
  <stroke id="183" atlas="0" sx="555" sy="277" w="7" h="13" x="313" y="63" layer="1" colour="#806A60" size="8.58">
    <point x="319.5" y="69.5" pressure="1.0"/>
  </stroke>
  <stroke id="184" atlas="0" sx="1436" sy="213" w="20" h="29" x="17" y="49" layer="1" colour="#906849" size="8.58">
    <point x="24.5" y="71.5" pressure="0.78"/>
    <point x="25.66" y="67.37" pressure="0.91"/>
    <point x="23.56" y="63.63" pressure="0.99"/>
    <point x="24.3" y="59.41" pressure="0.99"/>
    <point x="26.41" y="55.67" pressure="0.91"/>
    <point x="30.7" y="55.68" pressure="0.78"/>
  </stroke>
  <stroke id="185" atlas="0" sx="1624" sy="169" w="17" h="37" x="189" y="135" layer="1" colour="#CE9C6D" size="8.58">
    <point x="199.5" y="141.5" pressure="0.77"/>
    <point x="196.82" y="144.85" pressure="0.89"/>
    <point x="195.44" y="148.91" pressure="0.97"/>
    <point x="196.0" y="153.16" pressure="1.0"/>
    <point x="197.42" y="157.21" pressure="0.97"/>
    <point x="198.34" y="161.4" pressure="0.89"/>
    <point x="198.81" y="165.67" pressure="0.77"/>
  </stroke>
  <stroke id="186" atlas="0" sx="1271" sy="249" w="25" h="18" x="24" y="222" layer="1" colour="#BB9B8E" size="8.58">
    <point x="30.5" y="228.5" pressure="0.79"/>
    <point x="31.91" y="232.55" pressure="0.94"/>
    <point x="34.39" y="236.05" pressure="1.0"/>
    <point x="38.36" y="237.67" pressure="0.94"/>
    <point x="42.64" y="237.95" pressure="0.79"/>
  </stroke>
  <stroke id="187" atlas="0" sx="522" sy="117" w="24" h="50" x="27" y="0" layer="1" colour="#A9825F" size="8.58">
    <point x="33.5" y="41.5" pressure="0.74"/>
    <point x="37.45" y="43.18" pressure="0.81"/>
    <point x="39.35" y="39.33" pressure="0.88"/>
    <point x="39.78" y="35.06" pressure="0.94"/>
    <point x="38.34" y="31.02" pressure="0.98"/>
    <point x="35.12" y="28.19" pressure="1.0"/>
    <point x="37.37" y="24.54" pressure="1.0"/>
    <point x="37.71" y="20.26" pressure="0.98"/>
    <point x="41.07" y="17.59" pressure="0.94"/>
    <point x="41.87" y="13.38" pressure="0.88"/>
    <point x="42.89" y="9.21" pressure="0.81"/>
    <point x="45.13" y="5.55" pressure="0.74"/>
  </stroke>
  <stroke id="188" atlas="0" sx="1664" sy="213" w="22" h="28" x="137" y="185" layer="1" colour="#B9875C" size="8.58">
    <point x="152.5" y="191.5" pressure="0.77"/>
    <point x="149.97" y="194.96" pressure="0.89"/>
    <point x="151.15" y="199.09" pressure="0.97"/>
    <point x="151.04" y="203.38" pressure="1.0"/>
    <point x="147.87" y="206.26" pressure="0.97"/>
    <point x="143.97" y="204.46" pressure="0.89"/>
    <point x="144.82" y="200.26" pressure="0.77"/>
  </stroke>
  <stroke id="189" atlas="0" sx="563" sy="277" w="7" h="13" x="0" y="203" layer="1" colour="#6E4325" size="8.58">
    <point x="0.5" y="209.5" pressure="1.0"/>
  </stroke>
  <stroke id="190" atlas="0" sx="923" sy="249" w="21" h="20" x="299" y="76" layer="1" colour="#5A4741" size="8.58">
    <point x="305.5" y="89.5" pressure="0.79"/>
    <point x="308.29" y="86.24" pressure="0.94"/>
    <point x="311.86" y="83.86" pressure="1.0"/>
    <point x="315.98" y="82.68" pressure="0.94"/>
    <point x="319.03" y="85.7" pressure="0.79"/>
  </stroke>
  <stroke id="191" atlas="0" sx="83" sy="169" w="26" h="43" x="209" y="179" layer="1" colour="#8C6140" size="8.58">
    <point x="218.5" y="215.5" pressure="0.73"/>
    <point x="217.04" y="211.47" pressure="0.78"/>
    <point x="220.77" y="209.36" pressure="0.83"/>
    <point x="224.78" y="210.89" pressure="0.88"/>
    <point x="226.51" y="206.96" pressure="0.92"/>
    <point x="228.37" y="203.1" pressure="0.96"/>
    <point x="226.86" y="199.09" pressure="0.98"/>
    <point x="223.68" y="196.21" pressure="0.99"/>
    <point x="219.49" y="197.14" pressure="1.0"/>
    <point x="217.34" y="193.43" pressure="0.99"/>
    <point x="216.3" y="189.27" pressure="0.98"/>
    <point x="219.22" y="186.13" pressure="0.96"/>
    <point x="223.5" y="186.3" pressure="0.92"/>
    <point x="226.54" y="189.32" pressure="0.88"/>
    <point x="227.73" y="193.44" pressure="0.83"/>
    <point x="223.95" y="195.47" pressure="0.78"/>
    <point x="219.73" y="196.22" pressure="0.73"/>
  </stroke>
  <stroke id="192" atlas="0" sx="1392" sy="249" w="41" h="17" x="88" y="55" layer="1" colour="#B08A6E" size="8.58">
    <point x="94.5" y="61.5" pressure="0.75"/>
    <point x="96.91" y="65.05" pressure="0.85"/>
    <point x="100.96" y="63.62" pressure="0.93"/>
    <point x="104.83" y="61.78" pressure="0.98"/>
    <point x="108.0" y="64.67" pressure="1.0"/>
    <point x="112.23" y="63.97" pressure="0.98"/>
    <point x="116.42" y="63.06" pressure="0.93"/>
    <point x="120.48" y="61.67" pressure="0.85"/>
    <point x="122.96" y="65.18" pressure="0.75"/>
  </stroke>
  <stroke id="193" atlas="0" sx="625" sy="0" w="12" h="75" x="0" y="7" layer="1" colour="#A2887C" size="8.58">
    <point x="2.5" y="75.5" pressure="0.73"/>
    <point x="3.18" y="71.26" pressure="0.79"/>
    <point x="2.42" y="67.04" pressure="0.84"/>
    <point x="2.75" y="62.77" pressure="0.89"/>
    <point x="4.5" y="58.85" pressure="0.93"/>
    <point x="5.6" y="54.7" pressure="0.96"/>
    <point x="4.46" y="50.57" pressure="0.99"/>
    <point x="4.59" y="46.28" pressure="1.0"/>
    <point x="5.11" y="42.02" pressure="1.0"/>
    <point x="4.96" y="37.73" pressure="0.99"/>
    <point x="3.78" y="33.61" pressure="0.96"/>
    <point x="2.88" y="29.41" pressure="0.93"/>
    <point x="3.18" y="25.13" pressure="0.89"/>
    <point x="3.78" y="20.88" pressure="0.84"/>
    <point x="2.75" y="16.72" pressure="0.79"/>
    <point x="0.53" y="13.05" pressure="0.73"/>
  </stroke>
  <stroke id="194" atlas="0" sx="1702" sy="117" w="50" h="44" x="83" y="74" layer="1" colour="#644421" size="8.58">
    <point x="93.5" y="80.5" pressure="0.73"/>
    <point x="91.46" y="84.27" pressure="0.79"/>
    <point x="90.72" y="88.5" pressure="0.85"/>
    <point x="89.61" y="92.64" pressure="0.9"/>
    <point x="91.03" y="96.69" pressure="0.94"/>
    <point x="93.52" y="100.19" pressure="0.97"/>
    <point x="95.63" y="103.92" pressure="0.99"/>
    <point x="98.29" y="107.28" pressure="1.0"/>
    <point x="101.96" y="109.52" pressure="0.99"/>
    <point x="105.91" y="111.19" pressure="0.97"/>
    <point x="110.05" y="110.09" pressure="0.94"/>
    <point x="114.17" y="111.3" pressure="0.9"/>
    <point x="118.43" y="111.76" pressure="0.85"/>
    <point x="122.72" y="111.54" pressure="0.79"/>
    <point x="126.98" y="111.08" pressure="0.73"/>
  </stroke>
  <stroke id="195" atlas="0" sx="397" sy="249" w="33" h="24" x="170" y="216" layer="1" colour="#856251" size="8.58">
    <point x="195.5" y="222.5" pressure="0.77"/>
    <point x="196.13" y="226.74" pressure="0.89"/>
    <point x="191.92" y="227.54" pressure="0.97"/>
    <point x="188.11" y="229.52" pressure="1.0"/>
    <point x="184.52" y="231.86" pressure="0.97"/>
    <point x="180.42" y="233.13" pressure="0.89"/>
    <point x="176.33" y="234.43" pressure="0.77"/>
  </stroke>
  <stroke id="196" atlas="0" sx="1022" sy="249" w="25" h="19" x="283" y="124" layer="1" colour="#6D5544" size="8.58">
    <point x="301.5" y="136.5" pressure="0.79"/>
    <point x="301.51" y="132.21" pressure="0.94"/>
    <point x="297.45" y="130.81" pressure="1.0"/>
    <point x="293.18" y="130.41" pressure="0.94"/>
    <point x="289.28" y="132.2" pressure="0.79"/>
  </stroke>
  <stroke id="197" atlas="0" sx="1191" sy="249" w="26" h="18" x="264" y="80" layer="1" colour="#A78C73" size="8.58">
    <point x="270.5" y="91.5" pressure="0.79"/>
    <point x="271.93" y="87.45" pressure="0.94"/>
    <point x="276.21" y="87.6" pressure="1.0"/>
    <point x="279.73" y="90.06" pressure="0.94"/>
    <point x="283.67" y="91.76" pressure="0.79"/>
  </stroke>
  <stroke id="198" atlas="0" sx="1753" sy="213" w="18" h="28" x="12" y="193" layer="1" colour="#B09184" size="8.58">
    <point x="23.5" y="199.5" pressure="0.79"/>
    <point x="23.46" y="203.79" pressure="0.94"/>
    <point x="20.55" y="206.94" pressure="1.0"/>
    <point x="19.72" y="211.15" pressure="0.94"/>
    <point x="18.0" y="215.08" pressure="0.79"/>
  </stroke>
  <stroke id="199" atlas="0" sx="2022" sy="213" w="19" h="27" x="106" y="75" layer="1" colour="#17170B" size="8.58">
    <point x="113.5" y="95.5" pressure="0.79"/>
    <point x="112.57" y="91.31" pressure="0.94"/>
    <point x="113.5" y="87.12" pressure="1.0"/>
    <point x="115.13" y="83.16" pressure="0.94"/>
    <point x="118.93" y="81.16" pressure="0.79"/>
  </stroke>
  <stroke id="200" atlas="0" sx="1980" sy="213" w="20" h="27" x="133" y="42" layer="1" colour="#A98063" size="8.58">
    <point x="141.5" y="62.5" pressure="0.79"/>
    <point x="139.99" y="58.48" pressure="0.94"/>
    <point x="141.45" y="54.45" pressure="1.0"/>
    <point x="142.29" y="50.24" pressure="0.94"/>
    <point x="146.33" y="48.8" pressure="0.79"/>
  </stroke>
  <stroke id="201" atlas="0" sx="1234" sy="277" w="13" h="8" x="109" y="0" layer="1" colour="#6A442C" size="8.58">
    <point x="115.5" y="1.5" pressure="1.0"/>
  </stroke>
  <stroke id="202" atlas="0" sx="914" sy="213" w="15" h="31" x="0" y="197" layer="1" colour="#7B553C" size="8.58">
    <point x="2.5" y="203.5" pressure="0.78"/>
    <point x="5.87" y="206.16" pressure="0.91"/>
    <point x="8.14" y="209.79" pressure="0.99"/>
    <point x="7.32" y="214.0" pressure="0.99"/>
    <point x="5.81" y="218.02" pressure="0.91"/>
    <point x="3.63" y="221.71" pressure="0.78"/>
  </stroke>
  <stroke id="203" atlas="0" sx="628" sy="213" w="23" h="32" x="27" y="94" layer="1" colour="#B8947E" size="8.58">
    <point x="43.5" y="119.5" pressure="0.76"/>
    <point x="40.97" y="116.04" pressure="0.87"/>
    <point x="36.68" y="116.04" pressure="0.95"/>
    <point x="33.45" y="113.22" pressure="0.99"/>
    <point x="35.93" y="109.72" pressure="0.99"/>
    <point x="38.59" y="106.36" pressure="0.95"/>
    <point x="40.15" y="102.36" pressure="0.87"/>
    <point x="43.89" y="100.26" pressure="0.76"/>
  </stroke>
  <stroke id="204" atlas="0" sx="1495" sy="249" w="28" h="17" x="65" y="127" layer="1" colour="#7E4A27" size="8.58">
    <point x="71.5" y="133.5" pressure="0.79"/>
    <point x="74.33" y="136.72" pressure="0.94"/>
    <point x="78.62" y="136.59" pressure="1.0"/>
    <point x="82.83" y="137.39" pressure="0.94"/>
    <point x="86.34" y="134.92" pressure="0.79"/>
  </stroke>
  <stroke id="205" atlas="0" sx="1963" sy="249" w="30" h="15" x="121" y="107" layer="1" colour="#361A0F" size="8.58">
    <point x="144.5" y="115.5" pressure="0.79"/>
    <point x="140.21" y="115.54" pressure="0.94"/>
    <point x="136.23" y="113.95" pressure="1.0"/>
    <point x="131.95" y="114.32" pressure="0.94"/>
    <point x="127.74" y="115.12" pressure="0.79"/>
  </stroke>
  <stroke id="206" atlas="0" sx="614" sy="249" w="30" h="22" x="131" y="11" layer="1" colour="#7F5B41" size="8.58">
    <point x="137.5" y="17.5" pressure="0.78"/>
    <point x="141.32" y="19.45" pressure="0.91"/>
    <point x="145.41" y="20.76" pressure="0.99"/>
    <point x="149.53" y="21.95" pressure="0.99"/>
    <point x="150.21" y="26.18" pressure="0.91"/>
    <point x="154.48" y="26.57" pressure="0.78"/>
  </stroke>
  <stroke id="207" atlas="0" sx="1895" sy="169" w="21" h="36" x="108" y="16" layer="1" colour="#7B4F2D" size="8.58">
    <point x="116.5" y="45.5" pressure="0.76"/>
    <point x="115.29" y="41.38" pressure="0.87"/>
    <point x="118.71" y="38.79" pressure="0.95"/>
    <point x="118.37" y="34.52" pressure="0.99"/>
    <point x="115.22" y="31.61" pressure="0.99"/>
    <point x="116.69" y="27.58" pressure="0.95"/>
    <point x="120.69" y="26.02" pressure="0.87"/>
    <point x="122.32" y="22.06" pressure="0.76"/>
  </stroke>
  <stroke id="208" atlas="0" sx="20" sy="249" w="17" h="27" x="181" y="71" layer="1" colour="#AB7D54" size="8.58">
    <point x="191.5" y="77.5" pressure="0.79"/>
    <point x="187.73" y="79.54" pressure="0.94"/>
    <point x="189.16" y="83.59" pressure="1.0"/>
    <point x="190.3" y="87.73" pressure="0.94"/>
    <point x="191.83" y="91.73" pressure="0.79"/>
  </stroke>
  <stroke id="209" atlas="0" sx="90" sy="277" w="30" h="14" x="262" y="66" layer="1" colour="#A48F8B" size="8.58">
    <point x="285.5" y="73.5" pressure="0.79"/>
    <point x="281.32" y="72.55" pressure="0.94"/>
    <point x="277.03" y="72.52" pressure="1.0"/>
    <point x="272.79" y="73.18" pressure="0.94"/>
    <point x="268.58" y="74.03" pressure="0.79"/>
  </stroke>
  <stroke id="210" atlas="0" sx="110" sy="169" w="19" h="43" x="9" y="197" layer="1" colour="#B09285" size="8.58">
    <point x="21.5" y="203.5" pressure="0.75"/>
    <point x="19.05" y="207.02" pressure="0.84"/>
    <point x="18.7" y="211.3" pressure="0.91"/>
    <point x="17.07" y="215.27" pressure="0.97"/>
    <point x="16.55" y="219.53" pressure="1.0"/>
    <point x="16.87" y="223.8" pressure="1.0"/>
    <point x="15.91" y="227.99" pressure="0.97"/>
    <point x="16.98" y="232.14" pressure="0.91"/>
    <point x="18.03" y="236.3" pressure="0.84"/>
    <point x="20.44" y="239.85" pressure="0.75"/>
  </stroke>
  <stroke id="211" atlas="0" sx="1153" sy="213" w="33" h="30" x="113" y="210" layer="1" colour="#987464" size="8.58">
    <point x="139.5" y="238.5" pressure="0.76"/>
    <point x="136.49" y="235.45" pressure="0.87"/>
    <point x="133.66" y="232.22" pressure="0.95"/>
    <point x="131.34" y="228.61" pressure="0.99"/>
    <point x="127.76" y="226.25" pressure="0.99"/>
    <point x="125.26" y="222.77" pressure="0.95"/>
    <point x="121.69" y="220.39" pressure="0.87"/>
    <point x="119.43" y="216.74" pressure="0.76"/>
  </stroke>
  <stroke id="212" atlas="0" sx="1218" sy="249" w="26" h="18" x="112" y="63" layer="1" colour="#332510" size="8.58">
    <point x="118.5" y="74.5" pressure="0.79"/>
    <point x="119.11" y="70.25" pressure="0.94"/>
    <point x="123.38" y="70.61" pressure="1.0"/>
    <point x="127.63" y="71.23" pressure="0.94"/>
    <point x="131.77" y="72.33" pressure="0.79"/>
  </stroke>
  <stroke id="213" atlas="0" sx="1294" sy="213" w="49" h="29" x="110" y="110" layer="1" colour="#693313" size="8.58">
    <point x="152.5" y="132.5" pressure="0.74"/>
    <point x="149.06" y="129.93" pressure="0.82"/>
    <point x="146.25" y="126.69" pressure="0.9"/>
    <point x="143.37" y="123.52" pressure="0.95"/>
    <point x="140.35" y="120.47" pressure="0.99"/>
    <point x="137.66" y="117.13" pressure="1.0"/>
    <point x="133.4" y="116.6" pressure="0.99"/>
    <point x="129.2" y="117.49" pressure="0.95"/>
    <point x="124.92" y="117.75" pressure="0.9"/>
    <point x="120.66" y="117.24" pressure="0.82"/>
    <point x="116.6" y="115.85" pressure="0.74"/>
  </stroke>
  <stroke id="214" atlas="0" sx="561" sy="213" w="35" h="32" x="15" y="166" layer="1" colour="#AC8571" size="8.58">
    <point x="43.5" y="191.5" pressure="0.76"/>
    <point x="40.32" y="188.62" pressure="0.87"/>
    <point x="36.38" y="186.91" pressure="0.95"/>
    <point x="32.39" y="185.34" pressure="0.99"/>
    <point x="29.06" y="182.64" pressure="0.99"/>
    <point x="26.87" y="178.95" pressure="0.95"/>
    <point x="23.77" y="175.99" pressure="0.87"/>
    <point x="21.72" y="172.22" pressure="0.76"/>
  </stroke>
  <stroke id="215" atlas="0" sx="854" sy="249" w="22" h="21" x="139" y="146" layer="1" colour="#8D5222" size="8.58">
    <point x="154.5" y="156.5" pressure="0.79"/>
    <point x="151.5" y="153.44" pressure="0.94"/>
    <point x="147.26" y="152.77" pressure="1.0"/>
    <point x="145.98" y="156.86" pressure="0.94"/>
    <point x="147.04" y="161.02" pressure="0.79"/>
  </stroke>
  <stroke id="216" atlas="0" sx="605" sy="277" w="25" h="12" x="198" y="0" layer="1" colour="#976D47" size="8.58">
    <point x="216.5" y="0.5" pressure="0.79"/>
    <point x="215.62" y="4.7" pressure="0.94"/>
    <point x="211.34" y="5.06" pressure="1.0"/>
    <point x="207.5" y="3.15" pressure="0.94"/>
    <point x="204.18" y="0.44" pressure="0.79"/>
  </stroke>
  <stroke id="217" atlas="0" sx="1478" sy="213" w="17" h="29" x="162" y="101" layer="1" colour="#B78965" size="8.58">
    <point x="168.5" y="123.5" pressure="0.79"/>
    <point x="170.92" y="119.96" pressure="0.94"/>
    <point x="172.1" y="115.84" pressure="1.0"/>
    <point x="171.26" y="111.63" pressure="0.94"/>
    <point x="169.79" y="107.6" pressure="0.79"/>
  </stroke>
  <stroke id="218" atlas="0" sx="555" sy="249" w="23" h="23" x="268" y="70" layer="1" colour="#AD9C94" size="8.58">
    <point x="284.5" y="78.5" pressure="0.79"/>
    <point x="280.47" y="77.02" pressure="0.94"/>
    <point x="276.47" y="78.56" pressure="1.0"/>
    <point x="274.56" y="82.4" pressure="0.94"/>
    <point x="274.63" y="86.69" pressure="0.79"/>
  </stroke>
  <stroke id="219" atlas="0" sx="1733" sy="213" w="19" h="28" x="86" y="173" layer="1" colour="#B89073" size="8.58">
    <point x="98.5" y="179.5" pressure="0.79"/>
    <point x="96.8" y="183.44" pressure="0.94"/>
    <point x="94.27" y="186.91" pressure="1.0"/>
    <point x="94.58" y="191.18" pressure="0.94"/>
    <point x="92.07" y="194.67" pressure="0.79"/>
  </stroke>
  <stroke id="220" atlas="0" sx="1044" sy="277" w="13" h="9" x="271" y="0" layer="1" colour="#A27774" size="8.58">
    <point x="277.5" y="2.5" pressure="1.0"/>
  </stroke>
  <stroke id="221" atlas="0" sx="994" sy="249" w="27" h="19" x="6" y="14" layer="1" colour="#723F27" size="8.58">
    <point x="26.5" y="20.5" pressure="0.79"/>
    <point x="24.57" y="24.33" pressure="0.94"/>
    <point x="20.43" y="25.43" pressure="1.0"/>
    <point x="16.32" y="26.67" pressure="0.94"/>
    <point x="12.06" y="26.19" pressure="0.79"/>
  </stroke>
  <stroke id="222" atlas="0" sx="829" sy="249" w="24" h="21" x="84" y="46" layer="1" colour="#B18D70" size="8.58">
    <point x="99.5" y="60.5" pressure="0.79"/>
    <point x="101.0" y="56.48" pressure="0.94"/>
    <point x="98.56" y="52.95" pressure="1.0"/>
    <point x="94.28" y="52.66" pressure="0.94"/>
    <point x="90.13" y="53.74" pressure="0.79"/>
  </stroke>
  <stroke id="223" atlas="0" sx="2001" sy="213" w="20" h="27" x="300" y="146" layer="1" colour="#9E877D" size="8.58">
    <point x="316.5" y="152.5" pressure="0.79"/>
    <point x="313.35" y="155.42" pressure="0.94"/>
    <point x="310.87" y="158.92" pressure="1.0"/>
    <point x="308.83" y="162.69" pressure="0.94"/>
    <point x="306.85" y="166.49" pressure="0.79"/>
  </stroke>
  <stroke id="224" atlas="0" sx="597" sy="213" w="30" h="32" x="67" y="82" layer="1" colour="#B18662" size="8.58">
    <point x="73.5" y="88.5" pressure="0.77"/>
    <point x="76.2" y="91.84" pressure="0.89"/>
    <point x="78.41" y="95.51" pressure="0.97"/>
    <point x="81.51" y="98.47" pressure="1.0"/>
    <point x="84.28" y="101.75" pressure="0.97"/>
    <point x="87.39" y="104.71" pressure="0.89"/>
    <point x="90.9" y="107.18" pressure="0.77"/>
  </stroke>
  <stroke id="225" atlas="0" sx="1177" sy="0" w="30" h="61" x="248" y="15" layer="1" colour="#A4756F" size="8.58">
    <point x="271.5" y="21.5" pressure="0.73"/>
    <point x="268.25" y="24.3" pressure="0.78"/>
    <point x="264.84" y="21.69" pressure="0.83"/>
    <point x="260.58" y="22.16" pressure="0.88"/>
    <point x="258.68" y="26.01" pressure="0.92"/>
    <point x="258.6" y="30.3" pressure="0.96"/>
    <point x="258.26" y="34.58" pressure="0.98"/>
    <point x="256.33" y="38.41" pressure="0.99"/>
    <point x="254.54" y="42.31" pressure="1.0"/>
    <point x="255.57" y="46.47" pressure="0.99"/>
    <point x="258.01" y="50.0" pressure="0.98"/>
    <point x="260.99" y="53.08" pressure="0.96"/>
    <point x="262.85" y="56.95" pressure="0.92"/>
    <point x="265.97" y="59.88" pressure="0.88"/>
    <point x="266.09" y="64.17" pressure="0.83"/>
    <point x="267.86" y="68.08" pressure="0.78"/>
    <point x="271.99" y="69.24" pressure="0.73"/>
  </stroke>
  <stroke id="226" atlas="0" sx="773" sy="249" w="28" h="21" x="196" y="207" layer="1" colour="#85624C" size="8.58">
    <point x="202.5" y="221.5" pressure="0.79"/>
    <point x="205.23" y="218.19" pressure="0.94"/>
    <point x="208.9" y="215.96" pressure="1.0"/>
    <point x="213.06" y="214.93" pressure="0.94"/>
    <point x="217.22" y="213.88" pressure="0.79"/>
  </stroke>
  <stroke id="227" atlas="0" sx="1217" sy="213" w="20" h="30" x="4" y="68" layer="1" colour="#8D6342" size="8.58">
    <point x="17.5" y="74.5" pressure="0.78"/>
    <point x="16.46" y="78.66" pressure="0.91"/>
    <point x="17.29" y="82.87" pressure="0.99"/>
    <point x="17.15" y="87.16" pressure="0.99"/>
    <point x="14.01" y="90.08" pressure="0.91"/>
    <point x="10.19" y="92.04" pressure="0.78"/>
  </stroke>
  <stroke id="228" atlas="0" sx="1729" sy="249" w="30" h="16" x="75" y="166" layer="1" colour="#B68E72" size="8.58">
    <point x="98.5" y="175.5" pressure="0.79"/>
    <point x="94.61" y="173.69" pressure="0.94"/>
    <point x="90.32" y="173.63" pressure="1.0"/>
    <point x="86.17" y="172.55" pressure="0.94"/>
    <point x="81.88" y="172.74" pressure="0.79"/>
  </stroke>
  <stroke id="229" atlas="0" sx="758" sy="169" w="41" h="41" x="166" y="195" layer="1" colour="#734736" size="8.58">
    <point x="200.5" y="201.5" pressure="0.74"/>
    <point x="197.7" y="204.75" pressure="0.82"/>
    <point x="195.16" y="208.21" pressure="0.9"/>
    <point x="192.35" y="211.45" pressure="0.95"/>
    <point x="189.81" y="214.9" pressure="0.99"/>
    <point x="187.03" y="218.17" pressure="1.0"/>
    <point x="184.48" y="221.62" pressure="0.99"/>
    <point x="181.18" y="224.37" pressure="0.95"/>
    <point x="177.02" y="225.39" pressure="0.9"/>
    <point x="172.75" y="224.97" pressure="0.82"/>
    <point x="172.16" y="229.22" pressure="0.74"/>
  </stroke>
  <stroke id="230" atlas="0" sx="113" sy="249" w="34" h="26" x="150" y="140" layer="1" colour="#703A15" size="8.58">
    <point x="157.5" y="152.5" pressure="0.76"/>
    <point x="157.26" y="148.22" pressure="0.87"/>
    <point x="161.36" y="146.95" pressure="0.95"/>
    <point x="165.55" y="147.87" pressure="0.99"/>
    <point x="169.26" y="150.02" pressure="0.99"/>
    <point x="172.05" y="153.28" pressure="0.95"/>
    <point x="174.52" y="156.79" pressure="0.87"/>
    <point x="177.36" y="160.0" pressure="0.76"/>
  </stroke>
  <stroke id="231" atlas="0" sx="1687" sy="213" w="22" h="28" x="123" y="81" layer="1" colour="#7B5C28" size="8.58">
    <point x="135.5" y="102.5" pressure="0.78"/>
    <point x="137.42" y="98.66" pressure="0.91"/>
    <point x="137.79" y="94.39" pressure="0.99"/>
    <point x="136.85" y="90.2" pressure="0.99"/>
    <point x="133.61" y="87.4" pressure="0.91"/>
    <point x="129.61" y="88.96" pressure="0.78"/>
  </stroke>
  <stroke id="232" atlas="0" sx="800" sy="169" w="19" h="41" x="192" y="124" layer="1" colour="#C49363" size="8.58">
    <point x="202.5" y="158.5" pressure="0.76"/>
    <point x="202.62" y="154.21" pressure="0.87"/>
    <point x="204.13" y="150.2" pressure="0.95"/>
    <point x="203.85" y="145.92" pressure="0.99"/>
    <point x="203.99" y="141.63" pressure="0.99"/>
    <point x="202.93" y="137.47" pressure="0.95"/>
    <point x="201.03" y="133.62" pressure="0.87"/>
    <point x="198.47" y="130.18" pressure="0.76"/>
  </stroke>
  <stroke id="233" atlas="0" sx="196" sy="249" w="18" h="26" x="110" y="0" layer="1" colour="#754F34" size="8.58">
    <point x="119.5" y="5.5" pressure="0.79"/>
    <point x="117.31" y="9.19" pressure="0.94"/>
    <point x="120.65" y="11.88" pressure="1.0"/>
    <point x="119.08" y="15.87" pressure="0.94"/>
    <point x="116.87" y="19.55" pressure="0.79"/>
  </stroke>
  <stroke id="234" atlas="0" sx="672" sy="249" w="23" h="22" x="23" y="39" layer="1" colour="#A8805B" size="8.58">
    <point x="32.5" y="45.5" pressure="0.79"/>
    <point x="30.18" y="49.11" pressure="0.94"/>
    <point x="31.24" y="53.26" pressure="1.0"/>
    <point x="35.26" y="54.76" pressure="0.94"/>
    <point x="39.48" y="53.95" pressure="0.79"/>
  </stroke>
  <stroke id="235" atlas="0" sx="534" sy="277" w="10" h="13" x="310" y="219" layer="1" colour="#A28E88" size="8.58">
    <point x="316.5" y="225.5" pressure="1.0"/>
  </stroke>
  <stroke id="236" atlas="0" sx="417" sy="117" w="37" h="50" x="154" y="29" layer="1" colour="#A77D5C" size="8.58">
    <point x="184.5" y="72.5" pressure="0.74"/>
    <point x="182.46" y="68.73" pressure="0.81"/>
    <point x="178.18" y="68.41" pressure="0.87"/>
    <point x="174.32" y="66.54" pressure="0.92"/>
    <point x="173.28" y="62.37" pressure="0.97"/>
    <point x="173.45" y="58.09" pressure="0.99"/>
    <point x="173.07" y="53.82" pressure="1.0"/>
    <point x="172.53" y="49.56" pressure="0.99"/>
    <point x="171.33" y="45.44" pressure="0.97"/>
    <point x="169.92" y="41.39" pressure="0.92"/>
    <point x="167.04" y="38.21" pressure="0.87"/>
    <point x="164.17" y="35.02" pressure="0.81"/>
    <point x="160.3" y="36.85" pressure="0.74"/>
  </stroke>
  <stroke id="237" atlas="0" sx="0" sy="249" w="19" h="27" x="279" y="213" layer="1" colour="#8E7A6D" size="8.58">
    <point x="285.5" y="239.5" pressure="0.78"/>
    <point x="285.7" y="235.21" pressure="0.91"/>
    <point x="286.73" y="231.05" pressure="0.99"/>
    <point x="288.18" y="227.01" pressure="0.99"/>
    <point x="290.05" y="223.15" pressure="0.91"/>
    <point x="291.18" y="219.02" pressure="0.78"/>
  </stroke>
  <stroke id="238" atlas="0" sx="245" sy="249" w="24" h="25" x="27" y="140" layer="1" colour="#926141" size="8.58">
    <point x="33.5" y="146.5" pressure="0.79"/>
    <point x="34.91" y="150.55" pressure="0.94"/>
    <point x="37.05" y="154.27" pressure="1.0"/>
    <point x="40.57" y="156.72" pressure="0.94"/>
    <point x="44.23" y="158.96" pressure="0.79"/>
  </stroke>
  <stroke id="239" atlas="0" sx="780" sy="277" w="16" h="11" x="276" y="0" layer="1" colour="#9E6F6D" size="8.58">
    <point x="282.5" y="4.5" pressure="0.91"/>
    <point x="284.91" y="0.95" pressure="0.91"/>
  </stroke>
  <stroke id="240" atlas="0" sx="1956" sy="213" w="23" h="27" x="148" y="185" layer="1" colour="#C39670" size="8.58">
    <point x="158.5" y="191.5" pressure="0.78"/>
    <point x="155.6" y="194.66" pressure="0.91"/>
    <point x="154.83" y="198.88" pressure="0.99"/>
    <point x="156.25" y="202.92" pressure="0.99"/>
    <point x="159.97" y="205.07" pressure="0.91"/>
    <point x="164.25" y="204.88" pressure="0.78"/>
  </stroke>
  <stroke id="241" atlas="0" sx="38" sy="249" w="16" h="27" x="223" y="201" layer="1" colour="#A48267" size="8.58">
    <point x="232.5" y="207.5" pressure="0.79"/>
    <point x="229.69" y="210.74" pressure="0.94"/>
    <point x="230.79" y="214.89" pressure="1.0"/>
    <point x="232.42" y="218.86" pressure="0.94"/>
    <point x="229.25" y="221.75" pressure="0.79"/>
  </stroke>
  <stroke id="242" atlas="0" sx="645" sy="249" w="26" h="22" x="45" y="13" layer="1" colour="#8D674E" size="8.58">
    <point x="51.5" y="28.5" pressure="0.79"/>
    <point x="53.74" y="24.84" pressure="0.94"/>
    <point x="56.17" y="21.31" pressure="1.0"/>
    <point x="60.0" y="19.37" pressure="0.94"/>
    <point x="64.18" y="20.34" pressure="0.79"/>
  </stroke>
  <stroke id="243" atlas="0" sx="1156" sy="249" w="34" h="18" x="258" y="161" layer="1" colour="#C0ADAB" size="8.58">
    <point x="285.5" y="172.5" pressure="0.77"/>
    <point x="283.02" y="169.0" pressure="0.89"/>
    <point x="278.73" y="169.21" pressure="0.97"/>
    <point x="274.56" y="170.2" pressure="1.0"/>
    <point x="270.32" y="170.88" pressure="0.97"/>
    <point x="266.11" y="171.66" pressure="0.89"/>
    <point x="264.65" y="167.63" pressure="0.77"/>
  </stroke>
  <stroke id="244" atlas="0" sx="68" sy="249" w="44" h="26" x="275" y="146" layer="1" colour="#8D766A" size="8.58">
    <point x="312.5" y="152.5" pressure="0.75"/>
    <point x="309.62" y="155.68" pressure="0.84"/>
    <point x="307.27" y="159.27" pressure="0.91"/>
    <point x="304.94" y="162.87" pressure="0.97"/>
    <point x="301.04" y="164.66" pressure="1.0"/>
    <point x="297.07" y="163.02" pressure="1.0"/>
    <point x="293.61" y="160.5" pressure="0.97"/>
    <point x="289.82" y="158.49" pressure="0.91"/>
    <point x="285.54" y="158.16" pressure="0.84"/>
    <point x="281.34" y="159.01" pressure="0.75"/>
  </stroke>
  <stroke id="245" atlas="0" sx="732" sy="249" w="40" h="21" x="126" y="211" layer="1" colour="#7F5546" size="8.58">
    <point x="159.5" y="225.5" pressure="0.75"/>
    <point x="156.42" y="222.52" pressure="0.85"/>
    <point x="152.18" y="223.18" pressure="0.93"/>
    <point x="147.9" y="222.91" pressure="0.98"/>
    <point x="143.63" y="222.48" pressure="1.0"/>
    <point x="142.63" y="218.31" pressure="0.98"/>
    <point x="138.46" y="217.3" pressure="0.93"/>
    <point x="134.28" y="218.25" pressure="0.85"/>
    <point x="132.76" y="222.27" pressure="0.75"/>
  </stroke>
  <stroke id="246" atlas="0" sx="652" sy="213" w="17" h="32" x="166" y="101" layer="1" colour="#B0825C" size="8.58">
    <point x="172.5" y="126.5" pressure="0.78"/>
    <point x="173.51" y="122.33" pressure="0.91"/>
    <point x="174.77" y="118.23" pressure="0.99"/>
    <point x="176.33" y="114.23" pressure="0.99"/>
    <point x="175.3" y="110.07" pressure="0.91"/>
    <point x="172.27" y="107.03" pressure="0.78"/>
  </stroke>
  <stroke id="247" atlas="0" sx="1301" sy="169" w="15" h="38" x="140" y="32" layer="1" colour="#9B6B45" size="8.58">
    <point x="146.5" y="63.5" pressure="0.77"/>
    <point x="146.92" y="59.23" pressure="0.89"/>
    <point x="147.38" y="54.97" pressure="0.97"/>
    <point x="147.95" y="50.71" pressure="1.0"/>
    <point x="147.74" y="46.43" pressure="0.97"/>
    <point x="147.86" y="42.14" pressure="0.89"/>
    <point x="148.33" y="37.88" pressure="0.77"/>
  </stroke>
  <stroke id="248" atlas="0" sx="215" sy="249" w="29" h="25" x="35" y="24" layer="1" colour="#956E52" size="8.58">
    <point x="57.5" y="30.5" pressure="0.78"/>
    <point x="55.56" y="34.33" pressure="0.91"/>
    <point x="52.09" y="36.84" pressure="0.99"/>
    <point x="48.33" y="38.91" pressure="0.99"/>
    <point x="45.19" y="41.84" pressure="0.91"/>
    <point x="41.4" y="39.83" pressure="0.78"/>
  </stroke>
  <stroke id="249" atlas="0" sx="802" sy="249" w="26" h="21" x="80" y="6" layer="1" colour="#835D41" size="8.58">
    <point x="87.5" y="20.5" pressure="0.79"/>
    <point x="87.23" y="16.22" pressure="0.94"/>
    <point x="91.15" y="14.48" pressure="1.0"/>
    <point x="95.3" y="13.4" pressure="0.94"/>
    <point x="99.53" y="12.68" pressure="0.79"/>
  </stroke>
  <stroke id="250" atlas="0" sx="270" sy="249" w="21" h="25" x="112" y="78" layer="1" colour="#2C2529" size="8.58">
    <point x="118.5" y="84.5" pressure="0.79"/>
    <point x="122.42" y="86.23" pressure="0.94"/>
    <point x="121.9" y="90.49" pressure="1.0"/>
    <point x="125.77" y="92.36" pressure="0.94"/>
    <point x="125.02" y="96.58" pressure="0.79"/>
  </stroke>
  <stroke id="251" atlas="0" sx="464" sy="249" w="24" h="24" x="13" y="134" layer="1" colour="#855434" size="8.58">
    <point x="30.5" y="150.5" pressure="0.79"/>
    <point x="26.34" y="151.53" pressure="0.94"/>
    <point x="24.04" y="147.91" pressure="1.0"/>
    <point x="21.79" y="144.25" pressure="0.94"/>
    <point x="19.72" y="140.49" pressure="0.79"/>
  </stroke>
  <stroke id="252" atlas="0" sx="1087" sy="169" w="32" h="39" x="164" y="14" layer="1" colour="#99765A" size="8.58">
    <point x="170.5" y="20.5" pressure="0.75"/>
    <point x="172.45" y="24.32" pressure="0.85"/>
    <point x="175.24" y="27.58" pressure="0.93"/>
    <point x="178.41" y="30.47" pressure="0.98"/>
    <point x="179.86" y="34.51" pressure="1.0"/>
    <point x="181.74" y="38.36" pressure="0.98"/>
    <point x="184.33" y="41.78" pressure="0.93"/>
    <point x="185.23" y="45.98" pressure="0.85"/>
    <point x="189.39" y="47.03" pressure="0.75"/>
  </stroke>
  <stroke id="253" atlas="0" sx="1710" sy="213" w="22" h="28" x="193" y="0" layer="1" colour="#67472C" size="8.58">
    <point x="208.5" y="18.5" pressure="0.76"/>
    <point x="204.69" y="20.47" pressure="0.87"/>
    <point x="200.4" y="20.5" pressure="0.95"/>
    <point x="199.83" y="16.25" pressure="0.99"/>
    <point x="199.96" y="11.96" pressure="0.99"/>
    <point x="200.74" y="7.74" pressure="0.95"/>
    <point x="200.41" y="3.46" pressure="0.87"/>
    <point x="204.21" y="1.47" pressure="0.76"/>
  </stroke>
  <stroke id="254" atlas="0" sx="1917" sy="169" w="56" h="35" x="264" y="120" layer="1" colour="#7C614F" size="8.58">
    <point x="273.5" y="148.5" pressure="0.73"/>
    <point x="271.99" y="144.49" pressure="0.79"/>
    <point x="270.36" y="140.51" pressure="0.84"/>
    <point x="270.65" y="136.23" pressure="0.89"/>
    <point x="274.87" y="135.49" pressure="0.93"/>
    <point x="279.16" y="135.36" pressure="0.96"/>
    <point x="283.44" y="135.02" pressure="0.99"/>
    <point x="287.57" y="133.86" pressure="1.0"/>
    <point x="289.09" y="129.85" pressure="1.0"/>
    <point x="292.78" y="127.68" pressure="0.99"/>
    <point x="297.04" y="127.16" pressure="0.96"/>
    <point x="301.29" y="127.73" pressure="0.93"/>
    <point x="305.45" y="128.81" pressure="0.89"/>
    <point x="309.55" y="130.07" pressure="0.84"/>
    <point x="313.69" y="131.2" pressure="0.79"/>
    <point x="317.97" y="131.38" pressure="0.73"/>
  </stroke>
  <stroke id="255" atlas="0" sx="148" sy="249" w="26" h="26" x="197" y="190" layer="2" colour="#A27F6F" size="4.28">
    <point x="203.5" y="204.5" pressure="0.73"/>
    <point x="202.07" y="206.09" pressure="0.78"/>
    <point x="201.24" y="208.07" pressure="0.83"/>
    <point x="201.38" y="210.2" pressure="0.88"/>
    <point x="203.33" y="211.07" pressure="0.92"/>
    <point x="205.47" y="210.92" pressure="0.96"/>
    <point x="207.55" y="210.41" pressure="0.98"/>
    <point x="209.35" y="209.26" pressure="0.99"/>
    <point x="211.34" y="208.47" pressure="1.0"/>
    <point x="212.29" y="206.55" pressure="0.99"/>
    <point x="213.54" y="204.81" pressure="0.98"/>
    <point x="214.9" y="203.16" pressure="0.96"/>
    <point x="216.25" y="201.5" pressure="0.92"/>
    <point x="217.73" y="199.96" pressure="0.88"/>
    <point x="218.65" y="198.02" pressure="0.83"/>
    <point x="217.76" y="196.07" pressure="0.78"/>
    <point x="217.33" y="193.98" pressure="0.73"/>
  </stroke>
  <stroke id="256" atlas="0" sx="814" sy="277" w="10" h="11" x="310" y="64" layer="2" colour="#7F6A5F" size="4.28">
    <point x="314.5" y="68.5" pressure="0.85"/>
    <point x="316.56" y="69.08" pressure="1.0"/>
    <point x="318.44" y="70.09" pressure="0.85"/>
  </stroke>
  <stroke id="257" atlas="0" sx="631" sy="277" w="21" h="12" x="63" y="130" layer="2" colour="#7C482A" size="4.28">
    <point x="67.5" y="134.5" pressure="0.77"/>
    <point x="69.63" y="134.26" pressure="0.89"/>
    <point x="71.77" y="134.23" pressure="0.97"/>
    <point x="73.85" y="134.72" pressure="1.0"/>
    <point x="75.72" y="135.75" pressure="0.97"/>
    <point x="77.26" y="137.24" pressure="0.89"/>
    <point x="79.3" y="137.9" pressure="0.77"/>
  </stroke>
  <stroke id="258" atlas="0" sx="0" sy="277" w="17" h="15" x="56" y="133" layer="2" colour="#713B1A" size="4.28">
    <point x="66.5" y="137.5" pressure="0.77"/>
    <point x="68.46" y="138.35" pressure="0.89"/>
    <point x="68.09" y="140.46" pressure="0.97"/>
    <point x="66.07" y="141.17" pressure="1.0"/>
    <point x="64.13" y="142.07" pressure="0.97"/>
    <point x="62.34" y="143.24" pressure="0.89"/>
    <point x="60.35" y="144.03" pressure="0.77"/>
  </stroke>
  <stroke id="259" atlas="0" sx="1190" sy="277" w="5" h="9" x="0" y="99" layer="2" colour="#906E54" size="4.28">
    <point x="0.5" y="103.5" pressure="1.0"/>
  </stroke>
  <stroke id="260" atlas="0" sx="1196" sy="277" w="5" h="9" x="0" y="194" layer="2" colour="#734F35" size="4.28">
    <point x="0.5" y="198.5" pressure="1.0"/>
  </stroke>
  <stroke id="261" atlas="0" sx="55" sy="249" w="12" h="27" x="198" y="142" layer="2" colour="#C18F65" size="4.28">
    <point x="204.5" y="164.5" pressure="0.75"/>
    <point x="203.88" y="162.45" pressure="0.84"/>
    <point x="203.71" y="160.32" pressure="0.91"/>
    <point x="203.21" y="158.24" pressure="0.97"/>
    <point x="202.78" y="156.14" pressure="1.0"/>
    <point x="203.55" y="154.14" pressure="1.0"/>
    <point x="205.04" y="152.61" pressure="0.97"/>
    <point x="205.0" y="150.47" pressure="0.91"/>
    <point x="204.63" y="148.37" pressure="0.84"/>
    <point x="204.43" y="146.23" pressure="0.75"/>
  </stroke>
  <stroke id="262" atlas="0" sx="2020" sy="249" w="24" h="15" x="73" y="176" layer="2" colour="#AD8871" size="4.28">
    <point x="92.5" y="181.5" pressure="0.75"/>
    <point x="90.39" y="181.84" pressure="0.85"/>
    <point x="88.32" y="181.3" pressure="0.93"/>
    <point x="86.18" y="181.13" pressure="0.98"/>
    <point x="84.04" y="181.2" pressure="1.0"/>
    <point x="82.42" y="182.59" pressure="0.98"/>
    <point x="80.67" y="183.83" pressure="0.93"/>
    <point x="78.76" y="184.79" pressure="0.85"/>
    <point x="77.32" y="186.38" pressure="0.75"/>
  </stroke>
  <stroke id="263" atlas="0" sx="34" sy="277" w="13" h="15" x="95" y="185" layer="2" colour="#B38760" size="4.28">
    <point x="103.5" y="195.5" pressure="0.79"/>
    <point x="102.71" y="193.51" pressure="0.94"/>
    <point x="100.97" y="192.26" pressure="1.0"/>
    <point x="99.14" y="191.16" pressure="0.94"/>
    <point x="100.06" y="189.23" pressure="0.79"/>
  </stroke>
  <stroke id="264" atlas="0" sx="1048" sy="249" w="25" h="19" x="186" y="185" layer="2" colour="#71230C" size="4.28">
    <point x="190.5" y="199.5" pressure="0.73"/>
    <point x="191.71" y="197.73" pressure="0.79"/>
    <point x="193.22" y="196.22" pressure="0.84"/>
    <point x="195.15" y="195.3" pressure="0.89"/>
    <point x="197.29" y="195.29" pressure="0.93"/>
    <point x="199.43" y="195.23" pressure="0.96"/>
    <point x="201.27" y="194.13" pressure="0.99"/>
    <point x="203.36" y="193.65" pressure="1.0"/>
    <point x="205.5" y="193.65" pressure="1.0"/>
    <point x="206.22" y="191.64" pressure="0.99"/>
    <point x="204.73" y="190.09" pressure="0.96"/>
    <point x="202.62" y="190.42" pressure="0.93"/>
    <point x="200.5" y="190.69" pressure="0.89"/>
    <point x="198.37" y="190.98" pressure="0.84"/>
    <point x="196.57" y="192.13" pressure="0.79"/>
    <point x="194.87" y="193.44" pressure="0.73"/>
  </stroke>
  <stroke id="265" atlas="0" sx="1859" sy="249" w="14" h="16" x="162" y="14" layer="2" colour="#8A674E" size="4.28">
    <point x="166.5" y="18.5" pressure="0.79"/>
    <point x="168.32" y="19.63" pressure="0.94"/>
    <point x="169.16" y="21.6" pressure="1.0"/>
    <point x="170.05" y="23.54" pressure="0.94"/>
    <point x="171.23" y="25.33" pressure="0.79"/>
  </stroke>
  <stroke id="266" atlas="0" sx="696" sy="249" w="21" h="22" x="259" y="1" layer="2" colour="#A36E6E" size="4.28">
    <point x="273.5" y="17.5" pressure="0.73"/>
    <point x="271.55" y="18.38" pressure="0.8"/>
    <point x="269.41" y="18.36" pressure="0.86"/>
    <point x="267.3" y="18.01" pressure="0.91"/>
    <point x="265.18" y="17.72" pressure="0.95"/>
    <point x="264.08" y="15.88" pressure="0.98"/>
    <point x="265.89" y="14.73" pressure="1.0"/>
    <point x="267.85" y="13.89" pressure="1.0"/>
    <point x="269.74" y="12.88" pressure="0.98"/>
    <point x="270.34" y="10.83" pressure="0.95"/>
    <point x="271.53" y="9.05" pressure="0.91"/>
    <point x="273.54" y="8.32" pressure="0.86"/>
    <point x="275.11" y="6.87" pressure="0.8"/>
    <point x="276.07" y="4.95" pressure="0.73"/>
  </stroke>
  <stroke id="267" atlas="0" sx="1074" sy="249" w="16" h="19" x="53" y="221" layer="2" colour="#B7978B" size="4.28">
    <point x="59.5" y="239.5" pressure="0.74"/>
    <point x="60.58" y="237.65" pressure="0.82"/>
    <point x="60.06" y="235.58" pressure="0.9"/>
    <point x="59.92" y="233.44" pressure="0.95"/>
    <point x="59.13" y="231.45" pressure="0.99"/>
    <point x="57.27" y="230.4" pressure="1.0"/>
    <point x="57.8" y="228.33" pressure="0.99"/>
    <point x="58.77" y="226.42" pressure="0.95"/>
    <point x="60.91" y="226.31" pressure="0.9"/>
    <point x="62.59" y="224.99" pressure="0.82"/>
    <point x="64.37" y="226.18" pressure="0.74"/>
  </stroke>
  <stroke id="268" atlas="0" sx="1058" sy="277" w="13" h="9" x="307" y="9" layer="2" colour="#583B2D" size="4.28">
    <point x="319.5" y="13.5" pressure="0.79"/>
    <point x="317.36" y="13.37" pressure="0.94"/>
    <point x="315.23" y="13.2" pressure="1.0"/>
    <point x="313.09" y="13.22" pressure="0.94"/>
    <point x="310.96" y="13.0" pressure="0.79"/>
  </stroke>
  <stroke id="269" atlas="0" sx="231" sy="277" w="16" h="14" x="20" y="168" layer="2" colour="#A37E65" size="4.28">
    <point x="31.5" y="177.5" pressure="0.78"/>
    <point x="29.87" y="176.11" pressure="0.91"/>
    <point x="28.25" y="174.72" pressure="0.99"/>
    <point x="26.7" y="176.2" pressure="0.99"/>
    <point x="25.14" y="174.74" pressure="0.91"/>
    <point x="24.55" y="172.68" pressure="0.78"/>
  </stroke>
  <stroke id="270" atlas="0" sx="420" sy="277" w="18" h="13" x="302" y="227" layer="2" colour="#A08B86" size="4.28">
    <point x="319.5" y="231.5" pressure="0.75"/>
    <point x="317.36" y="231.64" pressure="0.85"/>
    <point x="315.29" y="232.14" pressure="0.93"/>
    <point x="313.2" y="232.63" pressure="0.98"/>
    <point x="311.12" y="233.11" pressure="1.0"/>
    <point x="309.17" y="234.01" pressure="0.98"/>
    <point x="307.73" y="235.59" pressure="0.93"/>
    <point x="306.94" y="237.58" pressure="0.85"/>
    <point x="306.99" y="239.72" pressure="0.75"/>
  </stroke>
  <stroke id="271" atlas="0" sx="578" sy="277" w="26" h="12" x="23" y="166" layer="2" colour="#A7836B" size="4.28">
    <point x="27.5" y="172.5" pressure="0.75"/>
    <point x="29.56" y="171.94" pressure="0.84"/>
    <point x="31.7" y="172.02" pressure="0.91"/>
    <point x="33.68" y="171.21" pressure="0.97"/>
    <point x="35.74" y="171.81" pressure="1.0"/>
    <point x="37.85" y="172.15" pressure="1.0"/>
    <point x="39.95" y="171.76" pressure="0.97"/>
    <point x="41.64" y="173.09" pressure="0.91"/>
    <point x="43.69" y="172.5" pressure="0.84"/>
    <point x="44.85" y="170.7" pressure="0.75"/>
  </stroke>
  <stroke id="272" atlas="0" sx="173" sy="277" w="20" h="14" x="200" y="216" layer="2" colour="#896043" size="4.28">
    <point x="213.5" y="220.5" pressure="0.76"/>
    <point x="215.41" y="221.46" pressure="0.87"/>
    <point x="214.46" y="223.38" pressure="0.95"/>
    <point x="212.37" y="223.83" pressure="0.99"/>
    <point x="210.25" y="224.1" pressure="0.99"/>
    <point x="208.23" y="224.82" pressure="0.95"/>
    <point x="206.17" y="225.41" pressure="0.87"/>
    <point x="204.05" y="225.66" pressure="0.76"/>
  </stroke>
  <stroke id="273" atlas="0" sx="521" sy="277" w="12" h="13" x="0" y="120" layer="2" colour="#916B4A" size="4.28">
    <point x="0.5" y="124.5" pressure="0.79"/>
    <point x="2.61" y="124.88" pressure="0.94"/>
    <point x="4.44" y="125.98" pressure="1.0"/>
    <point x="6.27" y="127.09" pressure="0.94"/>
    <point x="7.63" y="128.75" pressure="0.79"/>
  </stroke>
  <stroke id="274" atlas="0" sx="1317" sy="169" w="15" h="38" x="269" y="17" layer="2" colour="#997B71" size="4.28">
    <point x="273.5" y="50.5" pressure="0.73"/>
    <point x="275.18" y="49.17" pressure="0.78"/>
    <point x="276.71" y="47.68" pressure="0.83"/>
    <point x="277.83" y="45.85" pressure="0.88"/>
    <point x="278.65" y="43.87" pressure="0.92"/>
    <point x="279.25" y="41.82" pressure="0.96"/>
    <point x="279.58" y="39.71" pressure="0.98"/>
    <point x="279.66" y="37.57" pressure="0.99"/>
    <point x="279.06" y="35.51" pressure="1.0"/>
    <point x="277.69" y="33.87" pressure="0.99"/>
    <point x="276.24" y="32.3" pressure="0.98"/>
    <point x="275.29" y="30.38" pressure="0.96"/>
    <point x="275.76" y="28.29" pressure="0.92"/>
    <point x="276.73" y="26.38" pressure="0.88"/>
    <point x="277.52" y="24.39" pressure="0.83"/>
    <point x="278.45" y="22.47" pressure="0.78"/>
    <point x="280.13" y="21.14" pressure="0.73"/>
  </stroke>
  <stroke id="275" atlas="0" sx="379" sy="277" w="20" h="13" x="273" y="69" layer="2" colour="#A89691" size="4.28">
    <point x="288.5" y="77.5" pressure="0.77"/>
    <point x="287.06" y="75.92" pressure="0.89"/>
    <point x="285.43" y="74.52" pressure="0.97"/>
    <point x="283.35" y="74.04" pressure="1.0"/>
    <point x="281.21" y="74.08" pressure="0.97"/>
    <point x="279.08" y="74.29" pressure="0.89"/>
    <point x="276.99" y="74.72" pressure="0.77"/>
  </stroke>
  <stroke id="276" atlas="0" sx="1457" sy="213" w="20" h="29" x="189" y="196" layer="2" colour="#916E5B" size="4.28">
    <point x="204.5" y="200.5" pressure="0.74"/>
    <point x="203.05" y="202.07" pressure="0.81"/>
    <point x="201.49" y="203.53" pressure="0.87"/>
    <point x="199.91" y="204.99" pressure="0.92"/>
    <point x="198.69" y="206.74" pressure="0.97"/>
    <point x="197.39" y="208.44" pressure="0.99"/>
    <point x="195.96" y="210.03" pressure="1.0"/>
    <point x="194.5" y="211.6" pressure="0.99"/>
    <point x="193.48" y="213.48" pressure="0.97"/>
    <point x="193.57" y="215.62" pressure="0.92"/>
    <point x="193.32" y="217.74" pressure="0.87"/>
    <point x="193.94" y="219.79" pressure="0.81"/>
    <point x="195.63" y="221.11" pressure="0.74"/>
  </stroke>
  <stroke id="277" atlas="0" sx="1359" sy="249" w="17" h="18" x="298" y="79" layer="2" colour="#5B4741" size="4.28">
    <point x="302.5" y="92.5" pressure="0.77"/>
    <point x="303.26" y="90.5" pressure="0.89"/>
    <point x="304.32" y="88.64" pressure="0.97"/>
    <point x="305.46" y="86.83" pressure="1.0"/>
    <point x="306.73" y="85.11" pressure="0.97"/>
    <point x="308.64" y="84.13" pressure="0.89"/>
    <point x="310.48" y="83.05" pressure="0.77"/>
  </stroke>
  <stroke id="278" atlas="0" sx="248" sy="277" w="16" h="14" x="178" y="76" layer="2" colour="#AA856C" size="4.28">
    <point x="182.5" y="82.5" pressure="0.78"/>
    <point x="183.18" y="84.53" pressure="0.91"/>
    <point x="185.27" y="84.98" pressure="0.99"/>
    <point x="187.18" y="84.02" pressure="0.99"/>
    <point x="187.73" y="81.95" pressure="0.91"/>
    <point x="189.23" y="80.42" pressure="0.78"/>
  </stroke>
  <stroke id="279" atlas="0" sx="653" sy="277" w="20" h="12" x="285" y="198" layer="2" colour="#7B655C" size="4.28">
    <point x="289.5" y="205.5" pressure="0.77"/>
    <point x="289.9" y="203.4" pressure="0.89"/>
    <point x="292.04" y="203.26" pressure="0.97"/>
    <point x="294.15" y="202.94" pressure="1.0"/>
    <point x="296.28" y="202.7" pressure="0.97"/>
    <point x="298.42" y="202.69" pressure="0.89"/>
    <point x="300.31" y="203.69" pressure="0.77"/>
  </stroke>
  <stroke id="280" atlas="0" sx="297" sy="277" w="13" h="14" x="133" y="169" layer="2" colour="#77421D" size="4.28">
    <point x="139.5" y="173.5" pressure="0.79"/>
    <point x="141.14" y="174.87" pressure="0.94"/>
    <point x="141.41" y="176.99" pressure="1.0"/>
    <point x="139.63" y="178.18" pressure="0.94"/>
    <point x="137.57" y="178.76" pressure="0.79"/>
  </stroke>
  <stroke id="281" atlas="0" sx="1930" sy="249" w="32" h="15" x="262" y="163" layer="2" colour="#BEAAA8" size="4.28">
    <point x="289.5" y="172.5" pressure="0.73"/>
    <point x="288.13" y="170.85" pressure="0.8"/>
    <point x="286.77" y="169.2" pressure="0.86"/>
    <point x="284.94" y="168.1" pressure="0.91"/>
    <point x="282.8" y="168.12" pressure="0.95"/>
    <point x="280.71" y="168.58" pressure="0.98"/>
    <point x="278.64" y="169.12" pressure="1.0"/>
    <point x="276.58" y="169.7" pressure="1.0"/>
    <point x="274.48" y="170.11" pressure="0.98"/>
    <point x="272.35" y="170.36" pressure="0.95"/>
    <point x="270.23" y="170.62" pressure="0.91"/>
    <point x="268.09" y="170.72" pressure="0.86"/>
    <point x="266.01" y="171.23" pressure="0.8"/>
    <point x="266.37" y="173.34" pressure="0.73"/>
  </stroke>
  <stroke id="282" atlas="0" sx="1496" sy="213" w="16" h="29" x="10" y="193" layer="2" colour="#AC8F81" size="4.28">
    <point x="19.5" y="197.5" pressure="0.74"/>
    <point x="20.68" y="199.29" pressure="0.81"/>
    <point x="21.59" y="201.22" pressure="0.88"/>
    <point x="20.75" y="203.19" pressure="0.94"/>
    <point x="19.12" y="204.58" pressure="0.98"/>
    <point x="17.5" y="205.97" pressure="1.0"/>
    <point x="16.69" y="207.96" pressure="1.0"/>
    <point x="16.67" y="210.1" pressure="0.98"/>
    <point x="16.28" y="212.2" pressure="0.94"/>
    <point x="15.37" y="214.14" pressure="0.88"/>
    <point x="14.48" y="216.08" pressure="0.81"/>
    <point x="15.44" y="217.99" pressure="0.74"/>
  </stroke>
  <stroke id="283" atlas="0" sx="1072" sy="277" w="13" h="9" x="307" y="48" layer="2" colour="#81695F" size="4.28">
    <point x="319.5" y="52.5" pressure="0.79"/>
    <point x="317.36" y="52.5" pressure="0.94"/>
    <point x="315.22" y="52.5" pressure="1.0"/>
    <point x="313.08" y="52.5" pressure="0.94"/>
    <point x="310.99" y="52.03" pressure="0.79"/>
  </stroke>
  <stroke id="284" atlas="0" sx="48" sy="277" w="13" h="15" x="81" y="21" layer="2" colour="#8B6141" size="4.28">
    <point x="89.5" y="25.5" pressure="0.79"/>
    <point x="89.75" y="27.63" pressure="0.94"/>
    <point x="89.37" y="29.73" pressure="1.0"/>
    <point x="87.42" y="30.63" pressure="0.94"/>
    <point x="85.44" y="31.44" pressure="0.79"/>
  </stroke>
  <stroke id="285" atlas="0" sx="1840" sy="249" w="18" h="16" x="13" y="100" layer="2" colour="#A58068" size="4.28">
    <point x="26.5" y="110.5" pressure="0.76"/>
    <point x="24.73" y="111.71" pressure="0.87"/>
    <point x="23.09" y="110.33" pressure="0.95"/>
    <point x="22.7" y="108.22" pressure="0.99"/>
    <point x="21.39" y="106.53" pressure="0.99"/>
    <point x="20.34" y="104.67" pressure="0.95"/>
    <point x="18.24" y="105.07" pressure="0.87"/>
    <point x="17.89" y="107.18" pressure="0.76"/>
  </stroke>
  <stroke id="286" atlas="0" sx="194" sy="277" w="18" h="14" x="11" y="104" layer="2" colour="#A6826D" size="4.28">
    <point x="24.5" y="112.5" pressure="0.77"/>
    <point x="22.37" y="112.69" pressure="0.89"/>
    <point x="20.38" y="113.47" pressure="0.97"/>
    <point x="18.42" y="112.61" pressure="1.0"/>
    <point x="16.49" y="111.67" pressure="0.97"/>
    <point x="15.17" y="109.99" pressure="0.89"/>
    <point x="15.86" y="107.96" pressure="0.77"/>
  </stroke>
  <stroke id="287" atlas="0" sx="1364" sy="277" w="13" h="6" x="251" y="0" layer="2" colour="#B08D85" size="4.28">
    <point x="255.5" y="1.5" pressure="0.85"/>
    <point x="257.63" y="1.69" pressure="1.0"/>
    <point x="259.55" y="0.75" pressure="0.85"/>
  </stroke>
  <stroke id="288" atlas="0" sx="1917" sy="249" w="12" h="16" x="163" y="12" layer="2" colour="#9D7A60" size="4.28">
    <point x="167.5" y="16.5" pressure="0.79"/>
    <point x="167.49" y="18.64" pressure="0.94"/>
    <point x="169.29" y="19.8" pressure="1.0"/>
    <point x="169.27" y="21.94" pressure="0.94"/>
    <point x="170.17" y="23.88" pressure="0.79"/>
  </stroke>
  <stroke id="289" atlas="0" sx="1580" sy="169" w="21" h="37" x="90" y="77" layer="2" colour="#9C7942" size="4.28">
    <point x="97.5" y="81.5" pressure="0.73"/>
    <point x="95.68" y="82.63" pressure="0.78"/>
    <point x="94.82" y="84.58" pressure="0.83"/>
    <point x="94.84" y="86.72" pressure="0.88"/>
    <point x="94.69" y="88.86" pressure="0.92"/>
    <point x="94.52" y="90.99" pressure="0.96"/>
    <point x="94.96" y="93.09" pressure="0.98"/>
    <point x="95.61" y="95.12" pressure="0.99"/>
    <point x="96.1" y="97.21" pressure="1.0"/>
    <point x="97.08" y="99.11" pressure="0.99"/>
    <point x="98.53" y="100.69" pressure="0.98"/>
    <point x="99.89" y="102.34" pressure="0.96"/>
    <point x="100.84" y="104.26" pressure="0.92"/>
    <point x="102.05" y="106.02" pressure="0.88"/>
    <point x="103.56" y="107.54" pressure="0.83"/>
    <point x="105.22" y="108.88" pressure="0.78"/>
    <point x="107.02" y="110.05" pressure="0.73"/>
  </stroke>
  <stroke id="290" atlas="0" sx="1428" sy="277" w="9" h="5" x="116" y="0" layer="2" colour="#7D563B" size="4.28">
    <point x="120.5" y="0.5" pressure="1.0"/>
  </stroke>
  <stroke id="291" atlas="0" sx="1378" sy="277" w="13" h="6" x="45" y="0" layer="2" colour="#A78375" size="4.28">
    <point x="53.5" y="0.5" pressure="0.85"/>
    <point x="51.49" y="1.23" pressure="1.0"/>
    <point x="49.35" y="1.28" pressure="0.85"/>
  </stroke>
  <stroke id="292" atlas="0" sx="1907" sy="213" w="24" h="27" x="296" y="44" layer="2" colour="#81695F" size="4.28">
    <point x="316.5" y="52.5" pressure="0.73"/>
    <point x="314.36" y="52.5" pressure="0.78"/>
    <point x="312.22" y="52.38" pressure="0.83"/>
    <point x="310.29" y="51.45" pressure="0.88"/>
    <point x="308.45" y="50.37" pressure="0.92"/>
    <point x="306.43" y="49.66" pressure="0.96"/>
    <point x="304.33" y="49.24" pressure="0.98"/>
    <point x="302.21" y="48.93" pressure="0.99"/>
    <point x="301.02" y="50.71" pressure="1.0"/>
    <point x="301.27" y="52.83" pressure="0.99"/>
    <point x="301.89" y="54.88" pressure="0.98"/>
    <point x="302.65" y="56.88" pressure="0.96"/>
    <point x="302.91" y="59.0" pressure="0.92"/>
    <point x="302.75" y="61.14" pressure="0.88"/>
    <point x="302.66" y="63.27" pressure="0.83"/>
    <point x="302.71" y="65.41" pressure="0.78"/>
    <point x="300.89" y="66.54" pressure="0.73"/>
  </stroke>
  <stroke id="293" atlas="0" sx="579" sy="249" w="34" h="22" x="286" y="89" layer="2" colour="#896A5E" size="4.28">
    <point x="319.5" y="106.5" pressure="0.73"/>
    <point x="317.36" y="106.38" pressure="0.78"/>
    <point x="315.26" y="105.98" pressure="0.83"/>
    <point x="313.16" y="105.58" pressure="0.88"/>
    <point x="311.05" y="105.19" pressure="0.92"/>
    <point x="308.95" y="104.8" pressure="0.96"/>
    <point x="306.84" y="104.42" pressure="0.98"/>
    <point x="304.75" y="103.97" pressure="0.99"/>
    <point x="302.67" y="103.49" pressure="1.0"/>
    <point x="300.6" y="102.92" pressure="0.99"/>
    <point x="298.61" y="102.15" pressure="0.98"/>
    <point x="296.65" y="101.28" pressure="0.96"/>
    <point x="294.77" y="100.25" pressure="0.92"/>
    <point x="293.0" y="99.06" pressure="0.88"/>
    <point x="291.42" y="97.61" pressure="0.83"/>
    <point x="290.89" y="95.54" pressure="0.78"/>
    <point x="291.9" y="93.65" pressure="0.73"/>
  </stroke>
  <stroke id="294" atlas="0" sx="1649" sy="249" w="12" h="17" x="171" y="80" layer="2" colour="#9F7A5E" size="4.28">
    <point x="177.5" y="84.5" pressure="0.79"/>
    <point x="176.49" y="86.38" pressure="0.94"/>
    <point x="176.03" y="88.48" pressure="1.0"/>
    <point x="176.85" y="90.45" pressure="0.94"/>
    <point x="178.15" y="92.16" pressure="0.79"/>
  </stroke>
  <stroke id="295" atlas="0" sx="62" sy="277" w="13" h="15" x="127" y="95" layer="2" colour="#907636" size="4.28">
    <point x="131.5" y="105.5" pressure="0.79"/>
    <point x="132.25" y="103.5" pressure="0.94"/>
    <point x="134.37" y="103.81" pressure="1.0"/>
    <point x="135.42" y="101.95" pressure="0.94"/>
    <point x="136.01" y="99.89" pressure="0.79"/>
  </stroke>
  <stroke id="296" atlas="0" sx="324" sy="277" w="28" h="13" x="292" y="5" layer="2" colour="#583C2E" size="4.28">
    <point x="317.5" y="13.5" pressure="0.74"/>
    <point x="315.37" y="13.33" pressure="0.81"/>
    <point x="313.23" y="13.35" pressure="0.88"/>
    <point x="311.1" y="13.14" pressure="0.94"/>
    <point x="308.96" y="13.07" pressure="0.98"/>
    <point x="306.82" y="12.92" pressure="1.0"/>
    <point x="304.69" y="12.74" pressure="1.0"/>
    <point x="302.57" y="12.48" pressure="0.98"/>
    <point x="300.43" y="12.44" pressure="0.94"/>
    <point x="298.29" y="12.27" pressure="0.88"/>
    <point x="296.28" y="11.54" pressure="0.81"/>
    <point x="296.54" y="9.41" pressure="0.74"/>
  </stroke>
  <stroke id="297" atlas="0" sx="760" sy="277" w="19" h="11" x="270" y="160" layer="2" colour="#AF9B9A" size="4.28">
    <point x="284.5" y="164.5" pressure="0.78"/>
    <point x="282.38" y="164.82" pressure="0.91"/>
    <point x="280.34" y="165.45" pressure="0.99"/>
    <point x="278.28" y="166.03" pressure="0.99"/>
    <point x="276.2" y="166.52" pressure="0.91"/>
    <point x="274.08" y="166.86" pressure="0.78"/>
  </stroke>
  <stroke id="298" atlas="0" sx="885" sy="277" w="6" h="11" x="0" y="133" layer="2" colour="#8C6242" size="4.28">
    <point x="1.5" y="139.5" pressure="0.91"/>
    <point x="0.62" y="137.55" pressure="0.91"/>
  </stroke>
  <stroke id="299" atlas="0" sx="571" sy="277" w="6" h="13" x="0" y="48" layer="2" colour="#BEABA3" size="4.28">
    <point x="0.5" y="56.5" pressure="0.85"/>
    <point x="1.52" y="54.62" pressure="1.0"/>
    <point x="0.88" y="52.58" pressure="0.85"/>
  </stroke>
  <stroke id="300" atlas="0" sx="400" sy="277" w="19" h="13" x="301" y="72" layer="2" colour="#69574E" size="4.28">
    <point x="305.5" y="80.5" pressure="0.76"/>
    <point x="306.59" y="78.66" pressure="0.87"/>
    <point x="308.33" y="77.42" pressure="0.95"/>
    <point x="310.45" y="77.12" pressure="0.99"/>
    <point x="312.54" y="76.65" pressure="0.99"/>
    <point x="314.68" y="76.68" pressure="0.95"/>
    <point x="316.63" y="77.56" pressure="0.87"/>
    <point x="318.4" y="78.76" pressure="0.76"/>
  </stroke>
  <stroke id="301" atlas="0" sx="965" sy="249" w="28" h="19" x="102" y="112" layer="2" colour="#C49571" size="4.28">
    <point x="125.5" y="125.5" pressure="0.74"/>
    <point x="123.79" y="126.79" pressure="0.81"/>
    <point x="121.69" y="126.35" pressure="0.88"/>
    <point x="119.57" y="126.12" pressure="0.94"/>
    <point x="117.54" y="125.43" pressure="0.98"/>
    <point x="115.72" y="124.3" pressure="1.0"/>
    <point x="113.93" y="123.13" pressure="1.0"/>
    <point x="112.06" y="122.09" pressure="0.98"/>
    <point x="110.37" y="120.77" pressure="0.94"/>
    <point x="108.38" y="120.0" pressure="0.88"/>
    <point x="106.87" y="118.48" pressure="0.81"/>
    <point x="108.24" y="116.83" pressure="0.74"/>
  </stroke>
  <stroke id="302" atlas="0" sx="1280" sy="169" w="20" h="38" x="206" y="81" layer="2" colour="#A47E5F" size="4.28">
    <point x="218.5" y="85.5" pressure="0.73"/>
    <point x="220.43" y="86.43" pressure="0.78"/>
    <point x="221.49" y="88.29" pressure="0.83"/>
    <point x="221.31" y="90.42" pressure="0.88"/>
    <point x="220.94" y="92.53" pressure="0.92"/>
    <point x="219.5" y="94.11" pressure="0.96"/>
    <point x="218.28" y="95.87" pressure="0.98"/>
    <point x="217.31" y="97.78" pressure="0.99"/>
    <point x="215.96" y="99.44" pressure="1.0"/>
    <point x="215.06" y="101.38" pressure="0.99"/>
    <point x="213.77" y="103.08" pressure="0.98"/>
    <point x="212.69" y="104.93" pressure="0.96"/>
    <point x="211.3" y="106.56" pressure="0.92"/>
    <point x="210.5" y="108.55" pressure="0.88"/>
    <point x="212.1" y="109.96" pressure="0.83"/>
    <point x="211.9" y="112.09" pressure="0.78"/>
    <point x="212.1" y="114.23" pressure="0.73"/>
  </stroke>
  <stroke id="303" atlas="0" sx="674" sy="277" w="16" h="12" x="57" y="130" layer="2" colour="#7E3F1B" size="4.28">
    <point x="61.5" y="137.5" pressure="0.79"/>
    <point x="62.03" y="135.43" pressure="0.94"/>
    <point x="64.11" y="134.92" pressure="1.0"/>
    <point x="66.18" y="134.41" pressure="0.94"/>
    <point x="68.29" y="134.02" pressure="0.79"/>
  </stroke>
  <stroke id="304" atlas="0" sx="76" sy="277" w="13" h="15" x="81" y="20" layer="2" colour="#855C3E" size="4.28">
    <point x="87.5" y="24.5" pressure="0.79"/>
    <point x="89.09" y="25.94" pressure="0.94"/>
    <point x="89.34" y="28.06" pressure="1.0"/>
    <point x="87.86" y="29.61" pressure="0.94"/>
    <point x="85.77" y="30.09" pressure="0.79"/>
  </stroke>
  <stroke id="305" atlas="0" sx="1889" sy="249" w="13" h="16" x="300" y="87" layer="2" colour="#55403A" size="4.28">
    <point x="304.5" y="93.5" pressure="0.78"/>
    <point x="306.02" y="92.0" pressure="0.91"/>
    <point x="308.04" y="92.73" pressure="0.99"/>
    <point x="308.65" y="94.78" pressure="0.99"/>
    <point x="308.63" y="96.92" pressure="0.91"/>
    <point x="308.42" y="99.05" pressure="0.78"/>
  </stroke>
  <stroke id="306" atlas="0" sx="1392" sy="277" w="11" h="6" x="106" y="0" layer="2" colour="#8F644B" size="4.28">
    <point x="110.5" y="1.5" pressure="0.91"/>
    <point x="112.63" y="1.7" pressure="0.91"/>
  </stroke>
  <stroke id="307" atlas="0" sx="311" sy="277" w="12" h="14" x="161" y="189" layer="2" colour="#C09C88" size="4.28">
    <point x="165.5" y="198.5" pressure="0.79"/>
    <point x="167.64" y="198.45" pressure="0.94"/>
    <point x="168.73" y="196.61" pressure="1.0"/>
    <point x="167.09" y="195.24" pressure="0.94"/>
    <point x="165.75" y="193.57" pressure="0.79"/>
  </stroke>
  <stroke id="308" atlas="0" sx="1662" sy="249" w="11" h="17" x="1" y="67" layer="2" colour="#886953" size="4.28">
    <point x="5.5" y="79.5" pressure="0.79"/>
    <point x="6.03" y="77.43" pressure="0.94"/>
    <point x="7.21" y="75.64" pressure="1.0"/>
    <point x="7.3" y="73.5" pressure="0.94"/>
    <point x="7.75" y="71.41" pressure="0.79"/>
  </stroke>
  <stroke id="309" atlas="0" sx="1595" sy="249" w="19" h="17" x="131" y="175" layer="2" colour="#A06E40" size="4.28">
    <point x="136.5" y="179.5" pressure="0.76"/>
    <point x="135.89" y="181.55" pressure="0.87"/>
    <point x="137.79" y="182.54" pressure="0.95"/>
    <point x="139.91" y="182.27" pressure="0.99"/>
    <point x="142.03" y="182.62" pressure="0.99"/>
    <point x="143.91" y="183.64" pressure="0.95"/>
    <point x="145.45" y="185.12" pressure="0.87"/>
    <point x="146.1" y="187.16" pressure="0.76"/>
  </stroke>
  <stroke id="310" atlas="0" sx="1686" sy="249" w="10" h="17" x="198" y="154" layer="2" colour="#C59776" size="4.28">
    <point x="203.5" y="166.5" pressure="0.79"/>
    <point x="203.21" y="164.38" pressure="0.94"/>
    <point x="202.53" y="162.35" pressure="1.0"/>
    <point x="202.75" y="160.22" pressure="0.94"/>
    <point x="202.18" y="158.16" pressure="0.79"/>
  </stroke>
  <stroke id="311" atlas="0" sx="1760" sy="249" w="27" h="16" x="40" y="182" layer="2" colour="#A7816B" size="4.28">
    <point x="48.5" y="193.5" pressure="0.74"/>
    <point x="46.49" y="192.75" pressure="0.81"/>
    <point x="44.92" y="191.31" pressure="0.87"/>
    <point x="45.66" y="189.3" pressure="0.92"/>
    <point x="47.74" y="189.79" pressure="0.97"/>
    <point x="48.43" y="187.76" pressure="0.99"/>
    <point x="50.52" y="187.32" pressure="1.0"/>
    <point x="52.64" y="186.99" pressure="0.99"/>
    <point x="54.77" y="186.85" pressure="0.97"/>
    <point x="56.9" y="187.03" pressure="0.92"/>
    <point x="58.66" y="188.25" pressure="0.87"/>
    <point x="60.34" y="186.93" pressure="0.81"/>
    <point x="62.46" y="187.27" pressure="0.74"/>
  </stroke>
  <stroke id="312" atlas="0" sx="282" sy="277" w="14" h="14" x="87" y="11" layer="2" colour="#91694E" size="4.28">
    <point x="91.5" y="20.5" pressure="0.79"/>
    <point x="93.5" y="19.74" pressure="0.94"/>
    <point x="93.35" y="17.6" pressure="1.0"/>
    <point x="94.16" y="15.62" pressure="0.94"/>
    <point x="96.23" y="16.15" pressure="0.79"/>
  </stroke>
  <stroke id="313" atlas="0" sx="1297" sy="249" w="20" h="18" x="272" y="195" layer="2" colour="#89746A" size="4.28">
    <point x="287.5" y="208.5" pressure="0.76"/>
    <point x="286.61" y="206.56" pressure="0.87"/>
    <point x="285.02" y="205.11" pressure="0.95"/>
    <point x="283.18" y="204.02" pressure="0.99"/>
    <point x="281.19" y="203.25" pressure="0.99"/>
    <point x="279.2" y="202.45" pressure="0.95"/>
    <point x="277.44" y="201.24" pressure="0.87"/>
    <point x="276.29" y="199.43" pressure="0.76"/>
  </stroke>
  <stroke id="314" atlas="0" sx="1091" sy="249" w="12" h="19" x="168" y="116" layer="2" colour="#B07F56" size="4.28">
    <point x="172.5" y="130.5" pressure="0.78"/>
    <point x="173.99" y="128.96" pressure="0.91"/>
    <point x="174.52" y="126.89" pressure="0.99"/>
    <point x="175.07" y="124.82" pressure="0.99"/>
    <point x="174.91" y="122.68" pressure="0.91"/>
    <point x="175.05" y="120.55" pressure="0.78"/>
  </stroke>
  <stroke id="315" atlas="0" sx="1318" sy="249" w="20" h="18" x="206" y="208" layer="2" colour="#896045" size="4.28">
    <point x="210.5" y="220.5" pressure="0.75"/>
    <point x="212.5" y="221.26" pressure="0.84"/>
    <point x="214.56" y="221.83" pressure="0.91"/>
    <point x="215.57" y="219.94" pressure="0.97"/>
    <point x="214.73" y="217.97" pressure="1.0"/>
    <point x="216.1" y="216.32" pressure="1.0"/>
    <point x="217.41" y="214.63" pressure="0.97"/>
    <point x="217.51" y="212.49" pressure="0.91"/>
    <point x="219.61" y="212.07" pressure="0.84"/>
    <point x="221.74" y="211.89" pressure="0.75"/>
  </stroke>
  <stroke id="316" atlas="0" sx="1874" sy="249" w="14" h="16" x="158" y="105" layer="2" colour="#C59B7B" size="4.28">
    <point x="166.5" y="116.5" pressure="0.78"/>
    <point x="167.58" y="114.65" pressure="0.91"/>
    <point x="166.86" y="112.63" pressure="0.99"/>
    <point x="165.76" y="110.8" pressure="0.99"/>
    <point x="163.64" y="110.5" pressure="0.91"/>
    <point x="162.14" y="108.97" pressure="0.78"/>
  </stroke>
  <stroke id="317" atlas="0" sx="1903" sy="249" w="13" h="16" x="3" y="69" layer="2" colour="#8C6342" size="4.28">
    <point x="11.5" y="80.5" pressure="0.79"/>
    <point x="9.94" y="79.04" pressure="0.94"/>
    <point x="8.11" y="77.93" pressure="1.0"/>
    <point x="7.77" y="75.82" pressure="0.94"/>
    <point x="7.87" y="73.68" pressure="0.79"/>
  </stroke>
  <stroke id="318" atlas="0" sx="18" sy="277" w="15" h="15" x="144" y="126" layer="2" colour="#64300F" size="4.28">
    <point x="153.5" y="136.5" pressure="0.78"/>
    <point x="153.78" y="134.38" pressure="0.91"/>
    <point x="154.28" y="132.3" pressure="0.99"/>
    <point x="152.65" y="130.91" pressure="0.99"/>
    <point x="150.53" y="130.64" pressure="0.91"/>
    <point x="148.45" y="130.15" pressure="0.78"/>
  </stroke>
  <stroke id="319" atlas="0" sx="1602" sy="169" w="21" h="37" x="209" y="158" layer="2" colour="#8A5C31" size="4.28">
    <point x="223.5" y="162.5" pressure="0.73"/>
    <point x="223.77" y="164.62" pressure="0.78"/>
    <point x="225.32" y="166.1" pressure="0.83"/>
    <point x="225.19" y="168.24" pressure="0.88"/>
    <point x="223.06" y="168.35" pressure="0.92"/>
    <point x="221.44" y="169.75" pressure="0.96"/>
    <point x="219.94" y="171.28" pressure="0.98"/>
    <point x="218.44" y="172.8" pressure="0.99"/>
    <point x="218.33" y="174.94" pressure="1.0"/>
    <point x="218.54" y="177.07" pressure="0.99"/>
    <point x="218.25" y="179.19" pressure="0.98"/>
    <point x="217.34" y="181.13" pressure="0.96"/>
    <point x="216.97" y="183.23" pressure="0.92"/>
    <point x="216.72" y="185.36" pressure="0.88"/>
    <point x="215.8" y="187.29" pressure="0.83"/>
    <point x="214.82" y="189.19" pressure="0.78"/>
    <point x="213.61" y="190.96" pressure="0.73"/>
  </stroke>
  <stroke id="320" atlas="0" sx="149" sy="277" w="23" h="14" x="265" y="205" layer="2" colour="#A79387" size="4.28">
    <point x="283.5" y="214.5" pressure="0.75"/>
    <point x="282.75" y="212.5" pressure="0.85"/>
    <point x="281.42" y="210.82" pressure="0.93"/>
    <point x="279.61" y="209.68" pressure="0.98"/>
    <point x="277.51" y="209.27" pressure="1.0"/>
    <point x="275.38" y="209.47" pressure="0.98"/>
    <point x="273.38" y="210.24" pressure="0.93"/>
    <point x="271.56" y="211.36" pressure="0.85"/>
    <point x="269.77" y="212.52" pressure="0.75"/>
  </stroke>
  <stroke id="321" atlas="0" sx="1377" sy="249" w="14" h="18" x="3" y="77" layer="2" colour="#896548" size="4.28">
    <point x="7.5" y="81.5" pressure="0.78"/>
    <point x="7.86" y="83.61" pressure="0.91"/>
    <point x="9.28" y="85.21" pressure="0.99"/>
    <point x="10.17" y="87.15" pressure="0.99"/>
    <point x="10.79" y="89.2" pressure="0.91"/>
    <point x="12.17" y="90.84" pressure="0.78"/>
  </stroke>
  <stroke id="322" atlas="0" sx="911" sy="277" w="15" h="10" x="205" y="230" layer="2" colour="#916D54" size="4.28">
    <point x="215.5" y="239.5" pressure="0.78"/>
    <point x="213.37" y="239.35" pressure="0.91"/>
    <point x="211.29" y="238.85" pressure="0.99"/>
    <point x="209.4" y="237.84" pressure="0.99"/>
    <point x="209.41" y="235.7" pressure="0.91"/>
    <point x="210.93" y="234.2" pressure="0.78"/>
  </stroke>
  <stroke id="323" atlas="0" sx="691" sy="277" w="16" h="12" x="97" y="53" layer="2" colour="#967253" size="4.28">
    <point x="108.5" y="57.5" pressure="0.79"/>
    <point x="106.6" y="58.48" pressure="0.94"/>
    <point x="105.08" y="59.99" pressure="1.0"/>
    <point x="103.02" y="60.55" pressure="0.94"/>
    <point x="101.13" y="59.55" pressure="0.79"/>
  </stroke>
  <stroke id="324" atlas="0" sx="1322" sy="277" w="13" h="7" x="216" y="0" layer="2" colour="#A07650" size="4.28">
    <point x="220.5" y="0.5" pressure="0.81"/>
    <point x="221.13" y="2.55" pressure="0.98"/>
    <point x="223.26" y="2.61" pressure="0.98"/>
    <point x="224.37" y="0.77" pressure="0.81"/>
  </stroke>
  <stroke id="325" atlas="0" sx="265" sy="277" w="16" h="14" x="89" y="10" layer="2" colour="#7F573E" size="4.28">
    <point x="93.5" y="19.5" pressure="0.78"/>
    <point x="93.34" y="17.37" pressure="0.91"/>
    <point x="94.16" y="15.39" pressure="0.99"/>
    <point x="96.23" y="15.91" pressure="0.99"/>
    <point x="98.34" y="15.52" pressure="0.91"/>
    <point x="100.24" y="14.54" pressure="0.78"/>
  </stroke>
  <stroke id="326" atlas="0" sx="458" sy="277" w="16" h="13" x="301" y="74" layer="2" colour="#65524B" size="4.28">
    <point x="305.5" y="82.5" pressure="0.79"/>
    <point x="307.39" y="81.5" pressure="0.94"/>
    <point x="308.69" y="79.8" pressure="1.0"/>
    <point x="310.72" y="79.12" pressure="0.94"/>
    <point x="312.79" y="78.59" pressure="0.79"/>
  </stroke>
  <stroke id="327" atlas="0" sx="820" sy="169" w="13" h="41" x="150" y="36" layer="2" colour="#7D5333" size="4.28">
    <point x="158.5" y="40.5" pressure="0.73"/>
    <point x="158.21" y="42.62" pressure="0.78"/>
    <point x="157.3" y="44.56" pressure="0.83"/>
    <point x="157.12" y="46.69" pressure="0.88"/>
    <point x="156.79" y="48.8" pressure="0.92"/>
    <point x="155.77" y="50.69" pressure="0.96"/>
    <point x="154.62" y="52.49" pressure="0.98"/>
    <point x="155.67" y="54.36" pressure="0.99"/>
    <point x="156.84" y="56.14" pressure="1.0"/>
    <point x="157.4" y="58.21" pressure="0.99"/>
    <point x="157.2" y="60.34" pressure="0.98"/>
    <point x="156.24" y="62.26" pressure="0.96"/>
    <point x="155.22" y="64.13" pressure="0.92"/>
    <point x="154.53" y="66.16" pressure="0.88"/>
    <point x="154.27" y="68.28" pressure="0.83"/>
    <point x="154.32" y="70.42" pressure="0.78"/>
    <point x="153.99" y="72.54" pressure="0.73"/>
  </stroke>
  <stroke id="328" atlas="0" sx="1674" sy="249" w="11" h="17" x="199" y="157" layer="2" colour="#BE9273" size="4.28">
    <point x="203.5" y="169.5" pressure="0.79"/>
    <point x="204.34" y="167.53" pressure="0.94"/>
    <point x="204.88" y="165.46" pressure="1.0"/>
    <point x="204.34" y="163.39" pressure="0.94"/>
    <point x="203.87" y="161.3" pressure="0.79"/>
  </stroke>
  <stroke id="329" atlas="0" sx="708" sy="277" w="15" h="12" x="202" y="18" layer="2" colour="#725034" size="4.28">
    <point x="212.5" y="23.5" pressure="0.79"/>
    <point x="211.48" y="25.38" pressure="0.94"/>
    <point x="209.34" y="25.34" pressure="1.0"/>
    <point x="207.35" y="24.54" pressure="0.94"/>
    <point x="206.51" y="22.58" pressure="0.79"/>
  </stroke>
  <stroke id="330" atlas="0" sx="1104" sy="249" w="11" h="19" x="201" y="156" layer="2" colour="#B18156" size="4.28">
    <point x="205.5" y="170.5" pressure="0.78"/>
    <point x="206.44" y="168.58" pressure="0.91"/>
    <point x="207.0" y="166.51" pressure="0.99"/>
    <point x="206.99" y="164.37" pressure="0.99"/>
    <point x="206.42" y="162.31" pressure="0.91"/>
    <point x="206.02" y="160.21" pressure="0.78"/>
  </stroke>
  <stroke id="331" atlas="0" sx="1404" sy="277" w="11" h="6" x="0" y="0" layer="2" colour="#9C897A" size="4.28">
    <point x="0.5" y="0.5" pressure="0.81"/>
    <point x="2.64" y="0.48" pressure="0.98"/>
    <point x="4.46" y="1.6" pressure="0.98"/>
    <point x="6.33" y="0.56" pressure="0.81"/>
  </stroke>
  <stroke id="332" atlas="0" sx="1416" sy="277" w="11" h="6" x="260" y="0" layer="2" colour="#A37673" size="4.28">
    <point x="266.5" y="1.5" pressure="0.91"/>
    <point x="264.58" y="0.55" pressure="0.91"/>
  </stroke>
  <stroke id="333" atlas="0" sx="439" sy="277" w="18" h="13" x="197" y="71" layer="2" colour="#C19168" size="4.28">
    <point x="201.5" y="75.5" pressure="0.78"/>
    <point x="203.63" y="75.29" pressure="0.91"/>
    <point x="205.75" y="75.61" pressure="0.99"/>
    <point x="207.37" y="77.0" pressure="0.99"/>
    <point x="209.39" y="77.72" pressure="0.91"/>
    <point x="210.26" y="79.68" pressure="0.78"/>
  </stroke>
  <stroke id="334" atlas="0" sx="1550" sy="249" w="22" h="17" x="148" y="182" layer="2" colour="#C19D82" size="4.28">
    <point x="163.5" y="194.5" pressure="0.75"/>
    <point x="165.45" y="193.63" pressure="0.84"/>
    <point x="165.46" y="191.49" pressure="0.91"/>
    <point x="163.91" y="190.02" pressure="0.97"/>
    <point x="162.11" y="188.85" pressure="1.0"/>
    <point x="160.27" y="187.77" pressure="1.0"/>
    <point x="158.37" y="186.78" pressure="0.97"/>
    <point x="156.27" y="186.39" pressure="0.91"/>
    <point x="154.21" y="186.98" pressure="0.84"/>
    <point x="152.33" y="185.96" pressure="0.75"/>
  </stroke>
  <stroke id="335" atlas="0" sx="877" sy="249" w="17" h="21" x="51" y="22" layer="2" colour="#9F775C" size="4.28">
    <point x="59.5" y="26.5" pressure="0.74"/>
    <point x="60.75" y="28.24" pressure="0.82"/>
    <point x="61.48" y="30.25" pressure="0.9"/>
    <point x="63.04" y="31.71" pressure="0.95"/>
    <point x="61.95" y="33.56" pressure="0.99"/>
    <point x="62.51" y="35.62" pressure="1.0"/>
    <point x="63.2" y="37.65" pressure="0.99"/>
    <point x="61.34" y="38.7" pressure="0.95"/>
    <point x="59.39" y="37.84" pressure="0.9"/>
    <point x="57.25" y="37.86" pressure="0.82"/>
    <point x="55.13" y="38.18" pressure="0.74"/>
  </stroke>
  <stroke id="336" atlas="0" sx="121" sy="277" w="27" h="14" x="178" y="221" layer="2" colour="#886753" size="4.28">
    <point x="200.5" y="225.5" pressure="0.75"/>
    <point x="198.36" y="225.64" pressure="0.84"/>
    <point x="196.23" y="225.72" pressure="0.91"/>
    <point x="194.09" y="225.91" pressure="0.97"/>
    <point x="192.0" y="226.36" pressure="1.0"/>
    <point x="190.01" y="227.15" pressure="1.0"/>
    <point x="188.02" y="227.93" pressure="0.97"/>
    <point x="186.54" y="229.48" pressure="0.91"/>
    <point x="184.63" y="230.44" pressure="0.84"/>
    <point x="182.5" y="230.54" pressure="0.75"/>
  </stroke>
  <stroke id="337" atlas="0" sx="1012" sy="277" w="7" h="10" x="313" y="153" layer="3" colour="#B59E96" size="2.14">
    <point x="319.5" y="156.5" pressure="0.79"/>
    <point x="318.62" y="157.11" pressure="0.94"/>
    <point x="317.9" y="157.9" pressure="1.0"/>
    <point x="317.23" y="158.73" pressure="0.94"/>
    <point x="316.68" y="159.65" pressure="0.79"/>
  </stroke>
  <stroke id="338" atlas="0" sx="1113" sy="277" w="11" h="9" x="78" y="14" layer="3" colour="#A77E60" size="2.14">
    <point x="81.5" y="18.5" pressure="0.78"/>
    <point x="82.28" y="19.23" pressure="0.91"/>
    <point x="83.32" y="18.99" pressure="0.99"/>
    <point x="83.78" y="18.03" pressure="0.99"/>
    <point x="84.24" y="17.06" pressure="0.91"/>
    <point x="85.25" y="17.41" pressure="0.78"/>
  </stroke>
  <stroke id="339" atlas="0" sx="1149" sy="277" w="10" h="9" x="310" y="226" layer="3" colour="#93807A" size="2.14">
    <point x="319.5" y="229.5" pressure="0.77"/>
    <point x="318.44" y="229.65" pressure="0.89"/>
    <point x="317.39" y="229.87" pressure="0.97"/>
    <point x="316.37" y="230.19" pressure="1.0"/>
    <point x="315.38" y="230.58" pressure="0.97"/>
    <point x="314.36" y="230.91" pressure="0.89"/>
    <point x="313.36" y="231.3" pressure="0.77"/>
  </stroke>
  <stroke id="340" atlas="0" sx="1349" sy="277" w="4" h="7" x="316" y="120" layer="3" colour="#BFAAA9" size="2.14">
    <point x="319.5" y="123.5" pressure="1.0"/>
  </stroke>
  <stroke id="341" atlas="0" sx="825" sy="277" w="10" h="11" x="160" y="11" layer="3" colour="#785944" size="2.14">
    <point x="166.5" y="14.5" pressure="0.78"/>
    <point x="166.0" y="15.45" pressure="0.91"/>
    <point x="165.7" y="16.47" pressure="0.99"/>
    <point x="164.94" y="17.22" pressure="0.99"/>
    <point x="163.89" y="17.46" pressure="0.91"/>
    <point x="163.02" y="18.08" pressure="0.78"/>
  </stroke>
  <stroke id="342" atlas="0" sx="867" sy="277" w="8" h="11" x="208" y="18" layer="3" colour="#6F4C30" size="2.14">
    <point x="212.5" y="21.5" pressure="0.79"/>
    <point x="212.55" y="22.57" pressure="0.94"/>
    <point x="212.37" y="23.63" pressure="1.0"/>
    <point x="212.14" y="24.67" pressure="0.94"/>
    <point x="211.75" y="25.67" pressure="0.79"/>
  </stroke>
  <stroke id="343" atlas="0" sx="1160" sy="277" w="9" h="9" x="55" y="21" layer="3" colour="#AC846A" size="2.14">
    <point x="60.5" y="24.5" pressure="0.79"/>
    <point x="59.46" y="24.25" pressure="0.94"/>
    <point x="58.41" y="24.47" pressure="1.0"/>
    <point x="58.23" y="25.53" pressure="0.94"/>
    <point x="58.89" y="26.38" pressure="0.79"/>
  </stroke>
  <stroke id="344" atlas="0" sx="1125" sy="277" w="11" h="9" x="95" y="117" layer="3" colour="#996C43" size="2.14">
    <point x="102.5" y="122.5" pressure="0.79"/>
    <point x="101.64" y="121.87" pressure="0.94"/>
    <point x="100.84" y="121.15" pressure="1.0"/>
    <point x="99.83" y="120.8" pressure="0.94"/>
    <point x="98.86" y="120.35" pressure="0.79"/>
  </stroke>
  <stroke id="345" atlas="0" sx="956" sy="277" w="11" h="10" x="17" y="68" layer="3" colour="#926949" size="2.14">
    <point x="20.5" y="71.5" pressure="0.78"/>
    <point x="21.34" y="72.16" pressure="0.91"/>
    <point x="22.29" y="72.66" pressure="0.99"/>
    <point x="22.75" y="73.63" pressure="0.99"/>
    <point x="23.82" y="73.7" pressure="0.91"/>
    <point x="24.77" y="74.19" pressure="0.78"/>
  </stroke>
  <stroke id="346" atlas="0" sx="892" sy="277" w="18" h="10" x="84" y="167" layer="3" colour="#B2886F" size="2.14">
    <point x="98.5" y="170.5" pressure="0.73"/>
    <point x="98.31" y="171.55" pressure="0.8"/>
    <point x="97.98" y="172.57" pressure="0.86"/>
    <point x="97.54" y="173.55" pressure="0.91"/>
    <point x="96.47" y="173.48" pressure="0.95"/>
    <point x="95.41" y="173.62" pressure="0.98"/>
    <point x="94.35" y="173.69" pressure="1.0"/>
    <point x="93.28" y="173.62" pressure="1.0"/>
    <point x="92.23" y="173.42" pressure="0.98"/>
    <point x="91.2" y="173.13" pressure="0.95"/>
    <point x="90.16" y="172.89" pressure="0.91"/>
    <point x="89.09" y="172.9" pressure="0.86"/>
    <point x="88.34" y="173.66" pressure="0.8"/>
    <point x="87.27" y="173.6" pressure="0.73"/>
  </stroke>
  <stroke id="347" atlas="0" sx="718" sy="249" w="13" h="22" x="131" y="88" layer="3" colour="#694D1D" size="2.14">
    <point x="134.5" y="106.5" pressure="0.73"/>
    <point x="135.09" y="105.61" pressure="0.78"/>
    <point x="135.82" y="104.83" pressure="0.83"/>
    <point x="136.54" y="104.04" pressure="0.88"/>
    <point x="137.16" y="103.17" pressure="0.92"/>
    <point x="137.77" y="102.28" pressure="0.96"/>
    <point x="138.32" y="101.37" pressure="0.98"/>
    <point x="138.87" y="100.45" pressure="0.99"/>
    <point x="139.33" y="99.48" pressure="1.0"/>
    <point x="139.73" y="98.49" pressure="0.99"/>
    <point x="140.02" y="97.46" pressure="0.98"/>
    <point x="140.01" y="96.39" pressure="0.96"/>
    <point x="139.96" y="95.32" pressure="0.92"/>
    <point x="140.11" y="94.26" pressure="0.88"/>
    <point x="140.35" y="93.22" pressure="0.83"/>
    <point x="140.39" y="92.15" pressure="0.78"/>
    <point x="140.24" y="91.09" pressure="0.73"/>
  </stroke>
  <stroke id="348" atlas="0" sx="1462" sy="277" w="4" h="4" x="316" y="236" layer="3" colour="#B9A19F" size="2.14">
    <point x="319.5" y="239.5" pressure="1.0"/>
  </stroke>
  <stroke id="349" atlas="0" sx="1170" sy="277" w="9" h="9" x="215" y="0" layer="3" colour="#A27850" size="2.14">
    <point x="220.5" y="5.5" pressure="0.79"/>
    <point x="220.32" y="4.44" pressure="0.94"/>
    <point x="219.39" y="3.92" pressure="1.0"/>
    <point x="218.69" y="3.11" pressure="0.94"/>
    <point x="218.08" y="2.23" pressure="0.79"/>
  </stroke>
  <stroke id="350" atlas="0" sx="1100" sy="277" w="12" h="9" x="61" y="133" layer="3" colour="#6B3312" size="2.14">
    <point x="64.5" y="137.5" pressure="0.78"/>
    <point x="65.47" y="137.05" pressure="0.91"/>
    <point x="66.54" y="137.05" pressure="0.99"/>
    <point x="67.59" y="137.26" pressure="0.99"/>
    <point x="68.6" y="137.6" pressure="0.91"/>
    <point x="69.56" y="138.08" pressure="0.78"/>
  </stroke>
  <stroke id="351" atlas="0" sx="545" sy="277" w="9" h="13" x="196" y="73" layer="3" colour="#B47F55" size="2.14">
    <point x="199.5" y="76.5" pressure="0.76"/>
    <point x="200.12" y="77.37" pressure="0.87"/>
    <point x="200.61" y="78.32" pressure="0.95"/>
    <point x="201.14" y="79.25" pressure="0.99"/>
    <point x="201.04" y="80.32" pressure="0.99"/>
    <point x="200.31" y="81.1" pressure="0.95"/>
    <point x="200.9" y="81.99" pressure="0.87"/>
    <point x="201.5" y="82.88" pressure="0.76"/>
  </stroke>
  <stroke id="352" atlas="0" sx="724" sy="277" w="12" h="12" x="24" y="171" layer="3" colour="#A78061" size="2.14">
    <point x="32.5" y="179.5" pressure="0.75"/>
    <point x="32.9" y="178.51" pressure="0.85"/>
    <point x="32.46" y="177.53" pressure="0.93"/>
    <point x="31.5" y="177.07" pressure="0.98"/>
    <point x="30.43" y="177.08" pressure="1.0"/>
    <point x="29.38" y="176.87" pressure="0.98"/>
    <point x="28.85" y="175.93" pressure="0.93"/>
    <point x="28.05" y="175.23" pressure="0.85"/>
    <point x="27.24" y="174.53" pressure="0.75"/>
  </stroke>
  <stroke id="353" atlas="0" sx="1202" sy="277" w="15" h="8" x="258" y="0" layer="3" colour="#A37673" size="2.14">
    <point x="268.5" y="0.5" pressure="0.73"/>
    <point x="267.99" y="1.44" pressure="0.8"/>
    <point x="268.03" y="2.51" pressure="0.86"/>
    <point x="268.98" y="3.01" pressure="0.91"/>
    <point x="269.88" y="3.58" pressure="0.95"/>
    <point x="269.41" y="4.54" pressure="0.98"/>
    <point x="268.45" y="4.08" pressure="1.0"/>
    <point x="267.47" y="3.64" pressure="1.0"/>
    <point x="266.51" y="3.18" pressure="0.98"/>
    <point x="265.54" y="2.73" pressure="0.95"/>
    <point x="264.54" y="2.33" pressure="0.91"/>
    <point x="263.5" y="2.07" pressure="0.86"/>
    <point x="262.54" y="1.61" pressure="0.8"/>
    <point x="261.87" y="0.77" pressure="0.73"/>
  </stroke>
  <stroke id="354" atlas="0" sx="1218" sy="277" w="15" h="8" x="65" y="232" layer="3" colour="#B29182" size="2.14">
    <point x="76.5" y="239.5" pressure="0.74"/>
    <point x="76.38" y="238.44" pressure="0.81"/>
    <point x="75.94" y="237.46" pressure="0.87"/>
    <point x="75.18" y="236.71" pressure="0.92"/>
    <point x="74.84" y="235.69" pressure="0.97"/>
    <point x="73.82" y="235.4" pressure="0.99"/>
    <point x="72.94" y="236.01" pressure="1.0"/>
    <point x="72.04" y="236.59" pressure="0.99"/>
    <point x="71.14" y="237.17" pressure="0.97"/>
    <point x="70.09" y="237.38" pressure="0.92"/>
    <point x="69.58" y="238.32" pressure="0.87"/>
    <point x="68.83" y="239.08" pressure="0.81"/>
    <point x="68.07" y="239.83" pressure="0.74"/>
  </stroke>
  <stroke id="355" atlas="0" sx="737" sy="277" w="11" h="12" x="130" y="167" layer="3" colour="#77411D" size="2.14">
    <point x="137.5" y="175.5" pressure="0.76"/>
    <point x="136.53" y="175.05" pressure="0.87"/>
    <point x="135.55" y="174.61" pressure="0.95"/>
    <point x="134.73" y="173.93" pressure="0.99"/>
    <point x="134.13" y="173.04" pressure="0.99"/>
    <point x="133.53" y="172.15" pressure="0.95"/>
    <point x="133.43" y="171.09" pressure="0.87"/>
    <point x="134.46" y="170.81" pressure="0.76"/>
  </stroke>
  <stroke id="356" atlas="0" sx="847" sy="277" w="9" h="11" x="86" y="16" layer="3" colour="#8E6748" size="2.14">
    <point x="90.5" y="23.5" pressure="0.79"/>
    <point x="90.81" y="22.47" pressure="0.94"/>
    <point x="91.12" y="21.45" pressure="1.0"/>
    <point x="90.28" y="20.79" pressure="0.94"/>
    <point x="89.78" y="19.85" pressure="0.79"/>
  </stroke>
  <stroke id="357" atlas="0" sx="1297" sy="277" w="10" h="8" x="57" y="133" layer="3" colour="#733411" size="2.14">
    <point x="63.5" y="137.5" pressure="0.79"/>
    <point x="63.14" y="136.49" pressure="0.94"/>
    <point x="62.07" y="136.5" pressure="1.0"/>
    <point x="61.03" y="136.75" pressure="0.94"/>
    <point x="60.28" y="137.52" pressure="0.79"/>
  </stroke>
  <stroke id="358" atlas="0" sx="1438" sy="277" w="7" h="4" x="140" y="236" layer="3" colour="#997867" size="2.14">
    <point x="143.5" y="239.5" pressure="1.0"/>
  </stroke>
  <stroke id="359" atlas="0" sx="1137" sy="277" w="11" h="9" x="67" y="31" layer="3" colour="#875C3C" size="2.14">
    <point x="74.5" y="36.5" pressure="0.79"/>
    <point x="73.69" y="35.8" pressure="0.94"/>
    <point x="72.76" y="35.26" pressure="1.0"/>
    <point x="71.81" y="34.78" pressure="0.94"/>
    <point x="70.91" y="34.2" pressure="0.79"/>
  </stroke>
  <stroke id="360" atlas="0" sx="836" sy="277" w="10" h="11" x="218" y="0" layer="3" colour="#9A7048" size="2.14">
    <point x="221.5" y="6.5" pressure="0.77"/>
    <point x="222.55" y="6.3" pressure="0.89"/>
    <point x="223.42" y="6.92" pressure="0.97"/>
    <point x="224.48" y="6.76" pressure="1.0"/>
    <point x="224.6" y="5.69" pressure="0.97"/>
    <point x="224.22" y="4.69" pressure="0.89"/>
    <point x="223.9" y="3.67" pressure="0.77"/>
  </stroke>
  <stroke id="361" atlas="0" sx="980" sy="277" w="10" h="10" x="130" y="100" layer="3" colour="#866931" size="2.14">
    <point x="133.5" y="106.5" pressure="0.79"/>
    <point x="134.1" y="105.62" pressure="0.94"/>
    <point x="134.71" y="104.74" pressure="1.0"/>
    <point x="135.51" y="104.03" pressure="0.94"/>
    <point x="136.24" y="103.24" pressure="0.79"/>
  </stroke>
  <stroke id="362" atlas="0" sx="475" sy="277" w="16" h="13" x="248" y="206" layer="3" colour="#876B53" size="2.14">
    <point x="257.5" y="209.5" pressure="0.73"/>
    <point x="258.26" y="210.26" pressure="0.8"/>
    <point x="259.22" y="210.72" pressure="0.86"/>
    <point x="260.12" y="211.3" pressure="0.91"/>
    <point x="259.98" y="212.36" pressure="0.95"/>
    <point x="259.3" y="213.19" pressure="0.98"/>
    <point x="258.51" y="213.92" pressure="1.0"/>
    <point x="257.78" y="214.69" pressure="1.0"/>
    <point x="256.74" y="214.95" pressure="0.98"/>
    <point x="255.68" y="215.13" pressure="0.95"/>
    <point x="254.67" y="214.79" pressure="0.91"/>
    <point x="253.71" y="214.32" pressure="0.86"/>
    <point x="252.71" y="213.94" pressure="0.8"/>
    <point x="251.83" y="213.33" pressure="0.73"/>
  </stroke>
  <stroke id="363" atlas="0" sx="749" sy="277" w="10" h="12" x="9" y="152" layer="3" colour="#9C7860" size="2.14">
    <point x="15.5" y="160.5" pressure="0.77"/>
    <point x="14.76" y="159.73" pressure="0.89"/>
    <point x="14.41" y="158.72" pressure="0.97"/>
    <point x="14.25" y="157.66" pressure="1.0"/>
    <point x="14.02" y="156.62" pressure="0.97"/>
    <point x="13.58" y="155.64" pressure="0.89"/>
    <point x="12.56" y="155.95" pressure="0.77"/>
  </stroke>
  <stroke id="364" atlas="0" sx="492" sy="277" w="14" h="13" x="91" y="112" layer="3" colour="#93663D" size="2.14">
    <point x="101.5" y="121.5" pressure="0.75"/>
    <point x="100.71" y="120.78" pressure="0.84"/>
    <point x="99.77" y="120.26" pressure="0.91"/>
    <point x="98.8" y="119.82" pressure="0.97"/>
    <point x="97.76" y="119.57" pressure="1.0"/>
    <point x="96.97" y="118.85" pressure="1.0"/>
    <point x="96.72" y="117.81" pressure="0.97"/>
    <point x="95.97" y="117.04" pressure="0.91"/>
    <point x="95.55" y="116.06" pressure="0.84"/>
    <point x="94.51" y="115.84" pressure="0.75"/>
  </stroke>
  <stroke id="365" atlas="0" sx="857" sy="277" w="9" h="11" x="128" y="92" layer="3" colour="#70582C" size="2.14">
    <point x="133.5" y="95.5" pressure="0.79"/>
    <point x="133.27" y="96.54" pressure="0.94"/>
    <point x="132.6" y="97.38" pressure="1.0"/>
    <point x="131.98" y="98.25" pressure="0.94"/>
    <point x="131.86" y="99.32" pressure="0.79"/>
  </stroke>
  <stroke id="366" atlas="0" sx="943" sy="277" w="12" h="10" x="271" y="3" layer="3" colour="#9E6C6D" size="2.14">
    <point x="279.5" y="8.5" pressure="0.76"/>
    <point x="279.46" y="9.57" pressure="0.87"/>
    <point x="278.41" y="9.79" pressure="0.95"/>
    <point x="277.35" y="9.63" pressure="0.99"/>
    <point x="276.35" y="9.26" pressure="0.99"/>
    <point x="275.56" y="8.53" pressure="0.95"/>
    <point x="275.24" y="7.51" pressure="0.87"/>
    <point x="274.76" y="6.56" pressure="0.76"/>
  </stroke>
  <stroke id="367" atlas="0" sx="1336" sy="277" w="12" h="7" x="48" y="0" layer="3" colour="#B08F80" size="2.14">
    <point x="56.5" y="0.5" pressure="0.77"/>
    <point x="56.16" y="1.52" pressure="0.89"/>
    <point x="55.5" y="2.36" pressure="0.97"/>
    <point x="54.74" y="3.11" pressure="1.0"/>
    <point x="53.75" y="2.72" pressure="0.97"/>
    <point x="52.79" y="2.25" pressure="0.89"/>
    <point x="51.76" y="1.97" pressure="0.77"/>
  </stroke>
  <stroke id="368" atlas="0" sx="1028" sy="277" w="15" h="9" x="27" y="220" layer="3" colour="#BD9D90" size="2.14">
    <point x="30.5" y="224.5" pressure="0.75"/>
    <point x="31.36" y="225.13" pressure="0.84"/>
    <point x="32.25" y="224.54" pressure="0.91"/>
    <point x="33.18" y="224.0" pressure="0.97"/>
    <point x="33.93" y="224.76" pressure="1.0"/>
    <point x="34.69" y="225.52" pressure="1.0"/>
    <point x="35.71" y="225.18" pressure="0.97"/>
    <point x="36.76" y="225.39" pressure="0.91"/>
    <point x="37.74" y="225.81" pressure="0.84"/>
    <point x="38.8" y="225.96" pressure="0.75"/>
  </stroke>
  <stroke id="369" atlas="0" sx="1339" sy="249" w="19" h="18" x="118" y="93" layer="3" colour="#71592D" size="2.14">
    <point x="133.5" y="96.5" pressure="0.73"/>
    <point x="132.83" y="97.33" pressure="0.78"/>
    <point x="132.22" y="98.21" pressure="0.83"/>
    <point x="131.98" y="99.25" pressure="0.88"/>
    <point x="131.58" y="100.25" pressure="0.92"/>
    <point x="130.74" y="100.9" pressure="0.96"/>
    <point x="129.89" y="101.56" pressure="0.98"/>
    <point x="129.03" y="102.19" pressure="0.99"/>
    <point x="128.31" y="102.98" pressure="1.0"/>
    <point x="127.48" y="103.65" pressure="0.99"/>
    <point x="126.67" y="104.36" pressure="0.98"/>
    <point x="125.95" y="105.15" pressure="0.96"/>
    <point x="125.07" y="105.75" pressure="0.92"/>
    <point x="124.18" y="106.36" pressure="0.88"/>
    <point x="123.14" y="106.61" pressure="0.83"/>
    <point x="122.12" y="106.93" pressure="0.78"/>
    <point x="121.15" y="107.37" pressure="0.73"/>
  </stroke>
  <stroke id="370" atlas="0" sx="876" sy="277" w="8" h="11" x="131" y="174" layer="3" colour="#96632E" size="2.14">
    <point x="135.5" y="177.5" pressure="0.79"/>
    <point x="134.63" y="178.13" pressure="0.94"/>
    <point x="134.68" y="179.2" pressure="1.0"/>
    <point x="134.61" y="180.26" pressure="0.94"/>
    <point x="134.87" y="181.3" pressure="0.79"/>
  </stroke>
  <stroke id="371" atlas="0" sx="1261" sy="277" w="11" h="8" x="173" y="80" layer="3" colour="#B28D73" size="2.14">
    <point x="180.5" y="84.5" pressure="0.79"/>
    <point x="179.7" y="83.79" pressure="0.94"/>
    <point x="178.93" y="84.53" pressure="1.0"/>
    <point x="177.89" y="84.25" pressure="0.94"/>
    <point x="176.93" y="83.79" pressure="0.79"/>
  </stroke>
  <stroke id="372" atlas="0" sx="1086" sy="277" w="13" h="9" x="155" y="193" layer="3" colour="#B6927A" size="2.14">
    <point x="164.5" y="196.5" pressure="0.75"/>
    <point x="163.75" y="197.26" pressure="0.85"/>
    <point x="162.8" y="197.76" pressure="0.93"/>
    <point x="161.81" y="197.34" pressure="0.98"/>
    <point x="160.83" y="197.77" pressure="1.0"/>
    <point x="159.78" y="198.0" pressure="0.98"/>
    <point x="158.79" y="197.6" pressure="0.93"/>
    <point x="158.01" y="196.87" pressure="0.85"/>
    <point x="158.58" y="195.97" pressure="0.75"/>
  </stroke>
  <stroke id="373" atlas="0" sx="927" sy="277" w="15" h="10" x="103" y="46" layer="3" colour="#9C7558" size="2.14">
    <point x="114.5" y="52.5" pressure="0.75"/>
    <point x="113.56" y="51.99" pressure="0.84"/>
    <point x="112.53" y="51.69" pressure="0.91"/>
    <point x="111.48" y="51.48" pressure="0.97"/>
    <point x="110.48" y="51.1" pressure="1.0"/>
    <point x="109.58" y="50.53" pressure="1.0"/>
    <point x="108.57" y="50.16" pressure="0.97"/>
    <point x="107.54" y="50.43" pressure="0.91"/>
    <point x="107.01" y="49.5" pressure="0.84"/>
    <point x="105.94" y="49.52" pressure="0.75"/>
  </stroke>
  <stroke id="374" atlas="0" sx="1273" sy="277" w="11" h="8" x="309" y="218" layer="3" colour="#B69F99" size="2.14">
    <point x="312.5" y="222.5" pressure="0.76"/>
    <point x="313.53" y="222.21" pressure="0.87"/>
    <point x="314.59" y="222.36" pressure="0.95"/>
    <point x="315.66" y="222.4" pressure="0.99"/>
    <point x="316.72" y="222.3" pressure="0.99"/>
    <point x="317.78" y="222.14" pressure="0.95"/>
    <point x="318.84" y="221.99" pressure="0.87"/>
    <point x="319.9" y="221.82" pressure="0.76"/>
  </stroke>
  <stroke id="375" atlas="0" sx="1002" sy="277" w="9" h="10" x="215" y="80" layer="3" colour="#AE8A6A" size="2.14">
    <point x="219.5" y="83.5" pressure="0.79"/>
    <point x="220.12" y="84.37" pressure="0.94"/>
    <point x="220.04" y="85.44" pressure="1.0"/>
    <point x="219.28" y="86.2" pressure="0.94"/>
    <point x="218.25" y="85.93" pressure="0.79"/>
  </stroke>
  <stroke id="376" atlas="0" sx="213" sy="277" w="17" h="14" x="52" y="153" layer="3" colour="#A17359" size="2.14">
    <point x="65.5" y="163.5" pressure="0.73"/>
    <point x="64.55" y="163.01" pressure="0.78"/>
    <point x="63.58" y="162.55" pressure="0.83"/>
    <point x="62.63" y="162.07" pressure="0.88"/>
    <point x="61.58" y="161.86" pressure="0.92"/>
    <point x="60.73" y="161.2" pressure="0.96"/>
    <point x="60.28" y="160.23" pressure="0.98"/>
    <point x="59.82" y="159.27" pressure="0.99"/>
    <point x="58.85" y="158.82" pressure="1.0"/>
    <point x="58.23" y="157.95" pressure="0.99"/>
    <point x="57.19" y="158.24" pressure="0.98"/>
    <point x="56.19" y="157.88" pressure="0.96"/>
    <point x="55.62" y="156.97" pressure="0.92"/>
    <point x="56.45" y="156.3" pressure="0.88"/>
    <point x="57.5" y="156.09" pressure="0.83"/>
    <point x="58.36" y="156.73" pressure="0.78"/>
    <point x="59.43" y="156.78" pressure="0.73"/>
  </stroke>
  <stroke id="377" atlas="0" sx="507" sy="277" w="13" h="13" x="154" y="151" layer="3" colour="#935721" size="2.14">
    <point x="157.5" y="159.5" pressure="0.73"/>
    <point x="158.23" y="160.28" pressure="0.79"/>
    <point x="159.19" y="160.75" pressure="0.85"/>
    <point x="160.21" y="160.42" pressure="0.9"/>
    <point x="161.07" y="159.78" pressure="0.94"/>
    <point x="161.93" y="159.14" pressure="0.97"/>
    <point x="162.79" y="158.5" pressure="0.99"/>
    <point x="163.28" y="157.55" pressure="1.0"/>
    <point x="163.32" y="156.48" pressure="0.99"/>
    <point x="163.23" y="155.42" pressure="0.97"/>
    <point x="162.69" y="154.49" pressure="0.94"/>
    <point x="161.7" y="154.92" pressure="0.9"/>
    <point x="160.83" y="155.53" pressure="0.85"/>
    <point x="159.91" y="156.08" pressure="0.79"/>
    <point x="158.88" y="155.82" pressure="0.73"/>
  </stroke>
  <stroke id="378" atlas="0" sx="968" sy="277" w="11" h="10" x="129" y="170" layer="3" colour="#976334" size="2.14">
    <point x="136.5" y="176.5" pressure="0.78"/>
    <point x="135.44" y="176.36" pressure="0.91"/>
    <point x="134.4" y="176.09" pressure="0.99"/>
    <point x="133.71" y="175.27" pressure="0.99"/>
    <point x="133.2" y="174.33" pressure="0.91"/>
    <point x="132.89" y="173.31" pressure="0.78"/>
  </stroke>
  <stroke id="379" atlas="0" sx="1248" sy="277" w="12" h="8" x="140" y="113" layer="3" colour="#442014" size="2.14">
    <point x="148.5" y="116.5" pressure="0.77"/>
    <point x="147.75" y="117.27" pressure="0.89"/>
    <point x="146.73" y="117.56" pressure="0.97"/>
    <point x="145.68" y="117.78" pressure="1.0"/>
    <point x="144.71" y="117.32" pressure="0.97"/>
    <point x="144.38" y="116.3" pressure="0.89"/>
    <point x="143.37" y="115.96" pressure="0.77"/>
  </stroke>
  <stroke id="380" atlas="0" sx="797" sy="277" w="16" h="11" x="271" y="11" layer="3" colour="#9F6B6D" size="2.14">
    <point x="274.5" y="15.5" pressure="0.73"/>
    <point x="275.56" y="15.61" pressure="0.78"/>
    <point x="276.63" y="15.48" pressure="0.83"/>
    <point x="277.55" y="14.94" pressure="0.88"/>
    <point x="278.59" y="14.71" pressure="0.92"/>
    <point x="279.66" y="14.81" pressure="0.96"/>
    <point x="280.68" y="15.13" pressure="0.98"/>
    <point x="281.64" y="14.66" pressure="0.99"/>
    <point x="282.67" y="14.97" pressure="1.0"/>
    <point x="283.43" y="15.72" pressure="0.99"/>
    <point x="283.37" y="16.79" pressure="0.98"/>
    <point x="282.33" y="17.02" pressure="0.96"/>
    <point x="281.26" y="17.03" pressure="0.92"/>
    <point x="280.26" y="17.42" pressure="0.88"/>
    <point x="279.26" y="17.81" pressure="0.83"/>
    <point x="278.28" y="18.24" pressure="0.78"/>
    <point x="277.24" y="18.47" pressure="0.73"/>
  </stroke>
  <stroke id="381" atlas="0" sx="1285" sy="277" w="11" h="8" x="82" y="204" layer="3" colour="#8B6550" size="2.14">
    <point x="89.5" y="207.5" pressure="0.79"/>
    <point x="88.45" y="207.72" pressure="0.94"/>
    <point x="87.48" y="208.16" pressure="1.0"/>
    <point x="86.59" y="207.56" pressure="0.94"/>
    <point x="85.6" y="207.95" pressure="0.79"/>
  </stroke>
  <stroke id="382" atlas="0" sx="991" sy="277" w="10" h="10" x="205" y="18" layer="3" colour="#553318" size="2.14">
    <point x="211.5" y="21.5" pressure="0.78"/>
    <point x="211.37" y="22.56" pressure="0.91"/>
    <point x="210.89" y="23.52" pressure="0.99"/>
    <point x="209.97" y="24.06" pressure="0.99"/>
    <point x="209.05" y="23.5" pressure="0.91"/>
    <point x="208.62" y="22.52" pressure="0.78"/>
  </stroke>
  <stroke id="383" atlas="0" sx="1354" sy="277" w="4" h="7" x="0" y="138" layer="3" colour="#90694A" size="2.14">
    <point x="0.5" y="141.5" pressure="1.0"/>
  </stroke>
  <stroke id="384" atlas="0" sx="1180" sy="277" w="9" h="9" x="274" y="4" layer="3" colour="#A17171" size="2.14">
    <point x="279.5" y="7.5" pressure="0.79"/>
    <point x="279.54" y="8.57" pressure="0.94"/>
    <point x="279.49" y="9.64" pressure="1.0"/>
    <point x="278.45" y="9.86" pressure="0.94"/>
    <point x="277.39" y="9.7" pressure="0.79"/>
  </stroke>
  <stroke id="385" atlas="0" sx="1359" sy="277" w="4" h="7" x="0" y="118" layer="3" colour="#947050" size="2.14">
    <point x="0.5" y="121.5" pressure="1.0"/>
  </stroke>
  <stroke id="386" atlas="0" sx="1446" sy="277" w="7" h="4" x="10" y="236" layer="3" colour="#A17D5D" size="2.14">
    <point x="13.5" y="239.5" pressure="1.0"/>
  </stroke>
  <stroke id="387" atlas="0" sx="1454" sy="277" w="7" h="4" x="237" y="236" layer="3" colour="#C0A48F" size="2.14">
    <point x="240.5" y="239.5" pressure="1.0"/>
  </stroke>
  <stroke id="388" atlas="0" sx="1020" sy="277" w="7" h="10" x="313" y="152" layer="3" colour="#B49D95" size="2.14">
    <point x="319.5" y="155.5" pressure="0.79"/>
    <point x="318.6" y="156.08" pressure="0.94"/>
    <point x="317.93" y="156.92" pressure="1.0"/>
    <point x="317.25" y="157.74" pressure="0.94"/>
    <point x="316.58" y="158.57" pressure="0.79"/>
  </stroke>
</painting>
