<?xml version="1.0" encoding="UTF-8"?>
<!-- XXE whose target is a named pipe (the test puts its path for FIFO): reading it would block -->
<!DOCTYPE chain [ <!ENTITY xxe SYSTEM "file://FIFO"> ]>
<chain version="1"><strokes><filter name="Grayscale"><param name="mode" value="&xxe;"/></filter></strokes></chain>
