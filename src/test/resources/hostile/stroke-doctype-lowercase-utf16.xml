<?xml version="1.0" encoding="UTF-8"?>
<!-- placeholder: the test re-encodes this file as UTF-16LE with a BOM, hiding a DOCTYPE from a byte scan -->
<!DOCTYPE painting [ <!ENTITY xxe SYSTEM "file://FIFO"> ]>
<painting version="1" width="8" height="6" image="&xxe;">
</painting>
