<?xml version="1.0" encoding="UTF-8"?>
<!-- Complex: ridges from a difference of Gaussians, then a blurred normal map. -->
<chain version="1" strokeAlpha="0.4">
  <strokes>
    <filter name="Grayscale"><param name="mode" value="average"/></filter>
    <filter name="DifferenceOfGaussians"><param name="sigmaSmall" value="1.0"/><param name="sigmaLarge" value="2.0"/></filter>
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
    <filter name="Blur"><param name="level" value="1"/><param name="weighting" value="gaussian"/></filter>
  </texture>
</chain>
