<?xml version="1.0" encoding="UTF-16"?>
<!-- placeholder: the test re-encodes this file as UTF-16LE with a BOM; chain files must be UTF-8 -->
<chain version="1"/>
