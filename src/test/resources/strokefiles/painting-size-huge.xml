<?xml version="1.0" encoding="UTF-8"?>
<!-- a 100000x100000 canvas: refused before any pixel buffer is allocated -->
<painting version="1" width="100000" height="100000" image="painting.png">
</painting>
