<?xml version="1.0" encoding="UTF-8"?>
<!-- a huge parameter value: the test puts 900000 characters in place of the value placeholder; the message must stay short -->
<chain version="1"><strokes><filter name="Blur"><param name="level" value="HUGE"/></filter></strokes></chain>
