<?xml version="1.0" encoding="UTF-8"?>
<!-- a parameter entity that pulls an external DTD (the FIFO again): out-of-band XXE -->
<!DOCTYPE painting [ <!ENTITY % remote SYSTEM "file://FIFO"> %remote; ]>
<painting version="1" width="8" height="6" image="painting.png">
</painting>
