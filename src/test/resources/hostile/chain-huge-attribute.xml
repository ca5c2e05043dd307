<?xml version="1.0" encoding="UTF-8"?>
<!-- huge attribute value: the test puts 900000 characters in place of the name placeholder (under the 1 MiB cap); the message must stay short -->
<chain version="1"><strokes><filter name="HUGE"/></strokes></chain>
