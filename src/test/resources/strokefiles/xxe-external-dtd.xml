<?xml version="1.0" encoding="UTF-8"?>
<!-- XXE: an external DTD fetched over the network -->
<!DOCTYPE painting SYSTEM "http://127.0.0.1:9/evil.dtd">
<painting version="1" width="8" height="6" image="painting.png">
</painting>
