<?xml version="1.0" encoding="UTF-8"?>
<!-- the colour image is a symbolic link (made by the test) to a file outside the folder -->
<painting version="1" width="8" height="6" image="link.png">
</painting>
