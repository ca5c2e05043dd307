<?xml version="1.0" encoding="UTF-8"?>
<!-- the page is declared after the strokes; one of them runs past the bottom of the 32x16 page -->
<painting version="1" width="8" height="6" image="painting.png">
  <atlas id="0" file="strokes-0.png"/>
  <stroke id="0" atlas="1" sx="0" sy="0" w="10" h="8" x="1" y="2"/>
  <stroke id="1" atlas="1" sx="0" sy="10" w="10" h="8" x="1" y="2"/>
  <atlas id="1" file="strokes-1.png"/>
</painting>
