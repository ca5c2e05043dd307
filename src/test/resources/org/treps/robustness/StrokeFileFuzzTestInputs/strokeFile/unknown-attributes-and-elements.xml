<?xml version="1.0" encoding="UTF-8"?>
<!-- later writers may add attributes and elements; v1 ignores them -->
<painting version="1" width="8" height="6" image="painting.png" author="someone">
  <atlas id="0" file="strokes-0.png" compression="9"/>
  <metadata><tool name="x"/></metadata>
  <stroke id="0" atlas="0" sx="0" sy="0" w="10" h="8" x="1" y="2" opacity="0.5"><note/></stroke>
</painting>
