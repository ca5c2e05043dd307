<?xml version="1.0" encoding="UTF-8"?>
<!-- some other XML file -->
<svg width="8" height="6">
</svg>
