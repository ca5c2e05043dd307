<?xml version="1.0" encoding="UTF-8"?>
<!-- XXE: an external entity that would read a local file -->
<!DOCTYPE painting [ <!ENTITY xxe SYSTEM "file:///etc/passwd"> ]>
<painting version="1" width="8" height="6" image="painting.png">
  <atlas id="0" file="&xxe;"/>
</painting>
