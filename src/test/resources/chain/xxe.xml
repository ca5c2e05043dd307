<?xml version="1.0" encoding="UTF-8"?>
<!-- Attack: external entity (XXE) that would read /etc/passwd into a parameter value. -->
<!DOCTYPE chain [ <!ENTITY secret SYSTEM "file:///etc/passwd"> ]>
<chain version="1" strokeAlpha="0.5">
  <strokes>
    <filter name="Grayscale"><param name="mode" value="&secret;"/></filter>
  </strokes>
</chain>
