<?xml version="1.0" encoding="UTF-8"?>
<!-- a flat painting: no atlas, no strokes; valid -->
<painting version="1" width="8" height="6" image="painting.png">
</painting>
