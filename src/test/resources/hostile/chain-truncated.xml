<?xml version="1.0" encoding="UTF-8"?>
<!-- truncated mid-element -->
<chain version="1" strokeAlpha="0.5">
  <strokes>
    <filter name="Blur"><param name="level" val
