<?xml version="1.0" encoding="UTF-8"?>
<!-- a canvas of zero height -->
<painting version="1" width="8" height="0" image="painting.png">
</painting>
