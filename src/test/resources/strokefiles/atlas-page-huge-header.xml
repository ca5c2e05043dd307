<?xml version="1.0" encoding="UTF-8"?>
<!-- an atlas page whose PNG header claims 100000x100000: refused from the header, never decoded -->
<painting version="1" width="8" height="6" image="painting.png">
  <atlas id="0" file="huge.png"/>
</painting>
