<?xml version="1.0" encoding="UTF-8"?>
<!-- wrong encoding: ISO-8859-1 bytes (é) in a file that must be UTF-8 -->
<chain version="1"/>
