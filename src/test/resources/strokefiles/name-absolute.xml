<?xml version="1.0" encoding="UTF-8"?>
<!-- an absolute atlas file name -->
<painting version="1" width="8" height="6" image="painting.png">
  <atlas id="0" file="/etc/passwd"/>
</painting>
