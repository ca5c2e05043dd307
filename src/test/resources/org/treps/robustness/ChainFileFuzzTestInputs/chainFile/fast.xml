<?xml version="1.0" encoding="UTF-8"?>
<!-- Fast (no edge detection): each stroke's gray is its stamp. -->
<chain version="1" strokeAlpha="0.5">
  <strokes>
    <filter name="Grayscale"><param name="mode" value="average"/></filter>
  </strokes>
  <texture>
    <filter name="NormalMap"><param name="method" value="four_cross"/><param name="strength" value="8.0"/></filter>
  </texture>
</chain>
