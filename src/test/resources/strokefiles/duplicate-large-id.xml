<?xml version="1.0" encoding="UTF-8"?>
<!-- two strokes share an id above the eager bit set (found by the sorted pass) -->
<painting version="1" width="8" height="6" image="painting.png">
  <atlas id="0" file="strokes-0.png"/>
  <stroke id="2000000000" atlas="0" sx="0" sy="0" w="10" h="8" x="1" y="2"/>
  <stroke id="0" atlas="0" sx="0" sy="0" w="10" h="8" x="1" y="2"/>
  <stroke id="2000000000" atlas="0" sx="0" sy="0" w="10" h="8" x="1" y="2"/>
</painting>
