<?xml version="1.0" encoding="UTF-8"?>
<!-- an int parameter far beyond the int range -->
<chain version="1"><strokes><filter name="Blur"><param name="level" value="99999999999999999999"/></filter></strokes></chain>
