<?xml version="1.0" encoding="UTF-8"?>
<fgcontrol-setup formatVersion="1" application="FGControl 0.1.0" setupUid="5b0f3a55-6f0e-4c1b-9b9e-0000000000a4" rootId="1000000">
 <object type="ThrowingThing" name="thing" id="1000001"/>
 <gui/>
</fgcontrol-setup>
