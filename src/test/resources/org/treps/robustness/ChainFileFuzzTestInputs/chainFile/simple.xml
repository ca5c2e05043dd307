<?xml version="1.0" encoding="UTF-8"?>
<!-- Simple (no strokes): the colour image's grayscale is the height. -->
<chain version="1" strokeAlpha="0.5">
  <strokes/>
  <texture>
    <filter name="Grayscale"><param name="mode" value="average"/></filter>
    <filter name="NormalMap"><param name="method" value="four_cross"/><param name="strength" value="8.0"/></filter>
  </texture>
</chain>
