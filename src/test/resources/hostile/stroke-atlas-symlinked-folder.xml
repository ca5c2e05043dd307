<?xml version="1.0" encoding="UTF-8"?>
<!-- the atlas lies in a sub-folder that is a symbolic link (made by the test) to a folder outside -->
<painting version="1" width="8" height="6" image="painting.png">
  <atlas id="0" file="sub/strokes-0.png"/>
</painting>
