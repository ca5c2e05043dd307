<?xml version="1.0" encoding="UTF-8"?>
<!-- a Windows-style escape -->
<painting version="1" width="8" height="6" image="painting.png">
  <atlas id="0" file="..\outside.png"/>
</painting>
