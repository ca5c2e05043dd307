<?xml version="1.0" encoding="UTF-8"?>
<!-- shared-mime-info: a double-click on a stroke painting's painting.xml or on an LP capture file opens TRePS -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-treps-painting">
    <comment>TRePS stroke painting</comment>
    <sub-class-of type="application/xml"/>
    <glob pattern="painting.xml" weight="80"/>
    <root-XML namespaceURI="" localName="painting"/>
  </mime-type>
  <mime-type type="application/x-treps-capture">
    <comment>Light-position (LP) capture file</comment>
    <sub-class-of type="text/plain"/>
    <glob pattern="*.lp"/>
  </mime-type>
</mime-info>
