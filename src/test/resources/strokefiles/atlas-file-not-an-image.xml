<?xml version="1.0" encoding="UTF-8"?>
<!-- an atlas page that is text, not an image -->
<painting version="1" width="8" height="6" image="painting.png">
  <atlas id="0" file="garbage.png"/>
</painting>
