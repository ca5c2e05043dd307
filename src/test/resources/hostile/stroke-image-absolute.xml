<?xml version="1.0" encoding="UTF-8"?>
<!-- the colour image name is an absolute path outside the folder -->
<painting version="1" width="8" height="6" image="/etc/passwd">
</painting>
