<?xml version="1.0" encoding="UTF-8"?>
<!-- wrong encoding: declared UTF-8 but the image name is ISO-8859-1 bytes (café) -->
<painting version="1" width="8" height="6" image="café.png">
</painting>
