<?xml version="1.0" encoding="UTF-8"?>
<!-- the atlas file is a symbolic link (made by the test) that points outside the folder -->
<painting version="1" width="8" height="6" image="painting.png">
  <atlas id="0" file="link.png"/>
</painting>
