<?xml version="1.0" encoding="UTF-8"?>
<!-- stroke size whose area overflows an int (65536 x 65536) -->
<painting version="1" width="8" height="6" image="painting.png">
  <atlas id="0" file="strokes-0.png"/>
  <stroke id="0" atlas="0" sx="0" sy="0" w="65536" h="65536" x="1" y="2"/>
</painting>
