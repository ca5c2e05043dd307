<?xml version="1.0" encoding="UTF-8"?>
<!-- a parameter entity pulling an external DTD (out-of-band XXE), doctype in lower case -->
<!doctype chain [ <!entity % remote SYSTEM "file://FIFO"> %remote; ]>
<chain version="1"/>
