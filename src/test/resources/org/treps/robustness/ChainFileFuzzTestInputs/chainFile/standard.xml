<?xml version="1.0" encoding="UTF-8"?>
<!-- Standard (the seed's performance table): ridges from Sobel edges mixed with the stroke's gray, heights rising with paint order. -->
<chain version="1" strokeAlpha="0.4">
  <strokes>
    <filter name="Grayscale"><param name="mode" value="average"/></filter>
    <filter name="EdgeDetector"><param name="operator" value="sobel"/><param name="normalisation" value="maximum"/></filter>
    <filter name="PaintBuildup">
      <param name="grayWeight" value="0.5"/>
      <param name="edgeWeight" value="0.5"/>
      <param name="function" value="linear"/>
      <param name="minHeight" value="0.2"/>
      <param name="maxHeight" value="1.0"/>
      <param name="invert" value="false"/>
    </filter>
  </strokes>
  <texture>
    <filter name="NormalMap"><param name="method" value="four_cross"/><param name="strength" value="8.0"/></filter>
  </texture>
</chain>
