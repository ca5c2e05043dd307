<?xml version="1.0" encoding="UTF-8"?>
<!-- baseline: every other fixture is this file with one thing broken; it must read -->
<painting version="1" width="8" height="6" image="painting.png">
  <atlas id="0" file="strokes-0.png"/>
  <atlas id="1" file="strokes-1.png"/>
  <stroke id="0" atlas="0" sx="0" sy="0" w="10" h="8" x="1" y="2"/>
  <stroke id="1" atlas="1" sx="2" sy="3" w="30" h="13" x="-5" y="4" layer="2" colour="#A05020" size="8">
    <point x="1.5" y="2.0" pressure="0.8"/>
    <point x="3.0" y="4.5" pressure="1.0"/>
  </stroke>
</painting>
