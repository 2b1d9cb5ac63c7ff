# central firmware
