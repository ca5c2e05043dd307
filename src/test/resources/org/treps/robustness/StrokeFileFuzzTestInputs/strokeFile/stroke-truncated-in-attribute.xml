<?xml version="1.0" encoding="UTF-8"?>
<!-- truncated in the middle of an attribute value -->
<painting version="1" width="8" height="6" image="painting.png">
  <atlas id="0" file="strokes-0.png"/>
  <stroke id="0" atlas="0" sx="0" sy="0" w="4" h="4" x="1" y="2
