<?xml version="1.0" encoding="UTF-8"?>
<!-- the colour image is 8x6 but the painting says 10x6 -->
<painting version="1" width="10" height="6" image="painting.png">
</painting>
