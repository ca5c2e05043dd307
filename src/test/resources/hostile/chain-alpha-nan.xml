<?xml version="1.0" encoding="UTF-8"?>
<!-- strokeAlpha NaN: passes a naive "< 0 or > 1" check -->
<chain version="1" strokeAlpha="NaN"/>
