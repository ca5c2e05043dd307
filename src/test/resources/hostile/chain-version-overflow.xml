<?xml version="1.0" encoding="UTF-8"?>
<!-- version beyond the int range -->
<chain version="4294967297"/>
