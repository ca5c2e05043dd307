<?xml version="1.0" encoding="UTF-8"?>
<!-- no width attribute -->
<painting version="1" height="6" image="painting.png">
</painting>
