<?xml version="1.0" encoding="UTF-8"?>
<!-- text after the root element -->
<painting version="1" width="8" height="6" image="painting.png">
</painting>
trailing words
