<?xml version="1.0" encoding="UTF-8"?>
<!-- huge attribute value: the test puts 8 million digits in place of the id placeholder; the message must stay one short line -->
<painting version="1" width="8" height="6" image="painting.png">
  <atlas id="0" file="strokes-0.png"/>
  <stroke id="HUGE" atlas="0" sx="0" sy="0" w="4" h="4" x="1" y="2"/>
</painting>
