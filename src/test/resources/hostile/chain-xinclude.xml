<?xml version="1.0" encoding="UTF-8"?>
<!-- XInclude asking to paste a local file in as text -->
<chain version="1" xmlns:xi="http://www.w3.org/2001/XInclude">
  <strokes><xi:include href="file:///etc/passwd" parse="text"/></strokes>
</chain>
