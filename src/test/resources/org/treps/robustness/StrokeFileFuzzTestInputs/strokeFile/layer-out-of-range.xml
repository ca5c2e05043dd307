<?xml version="1.0" encoding="UTF-8"?>
<!-- a layer number past the supported range -->
<painting version="1" width="8" height="6" image="painting.png">
  <atlas id="0" file="strokes-0.png"/>
  <stroke id="4" atlas="0" sx="0" sy="0" w="10" h="8" x="1" y="2" layer="70000"/>
</painting>
