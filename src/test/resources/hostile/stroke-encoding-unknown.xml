<?xml version="1.0" encoding="EBCDIC-NONSENSE-9"?>
<!-- wrong encoding: an encoding name no parser knows -->
<painting version="1" width="8" height="6" image="painting.png">
</painting>
