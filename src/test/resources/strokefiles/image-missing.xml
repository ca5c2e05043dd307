<?xml version="1.0" encoding="UTF-8"?>
<!-- the colour image named by the painting is not in the folder -->
<painting version="1" width="8" height="6" image="nothere.png">
</painting>
