<?xml version="1.0" encoding="UTF-8"?>
<!-- a future format version -->
<painting version="2" width="8" height="6" image="painting.png">
</painting>
