<?xml version="1.0" encoding="UTF-8"?>
<!-- atlas id below Integer.MIN_VALUE -->
<painting version="1" width="8" height="6" image="painting.png">
  <atlas id="-2147483649" file="strokes-0.png"/>
</painting>
