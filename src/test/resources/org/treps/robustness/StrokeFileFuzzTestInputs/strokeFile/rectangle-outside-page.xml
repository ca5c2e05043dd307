<?xml version="1.0" encoding="UTF-8"?>
<!-- a rectangle that runs past the right edge of its 64x64 page -->
<painting version="1" width="8" height="6" image="painting.png">
  <atlas id="0" file="strokes-0.png"/>
  <stroke id="0" atlas="0" sx="0" sy="0" w="10" h="8" x="1" y="2"/>
  <stroke id="1" atlas="0" sx="60" sy="0" w="10" h="8" x="1" y="2"/>
</painting>
