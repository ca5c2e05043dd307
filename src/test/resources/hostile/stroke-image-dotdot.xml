<?xml version="1.0" encoding="UTF-8"?>
<!-- the colour image name climbs out of the folder -->
<painting version="1" width="8" height="6" image="../outside.png">
</painting>
