<?xml version="1.0" encoding="UTF-8"?>
<!-- XXE whose target is a named pipe (the test puts its path for FIFO): reading it would block, so a refusal in time proves nothing was read -->
<!DOCTYPE painting [ <!ENTITY xxe SYSTEM "file://FIFO"> ]>
<painting version="1" width="8" height="6" image="&xxe;">
</painting>
