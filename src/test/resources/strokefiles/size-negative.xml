<?xml version="1.0" encoding="UTF-8"?>
<!-- a stroke with negative height -->
<painting version="1" width="8" height="6" image="painting.png">
  <atlas id="0" file="strokes-0.png"/>
  <stroke id="3" atlas="0" sx="0" sy="0" w="4" h="-3" x="1" y="2"/>
</painting>
