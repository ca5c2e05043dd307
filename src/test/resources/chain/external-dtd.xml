<?xml version="1.0" encoding="UTF-8"?>
<!-- Attack: an external DTD fetched over the network (out-of-band exfiltration). -->
<!doctype chain SYSTEM "http://attacker.invalid/evil.dtd">
<chain version="1"/>
