<?xml version="1.0" encoding="UTF-8"?>
<!-- no version attribute -->
<painting width="8" height="6" image="painting.png">
</painting>
