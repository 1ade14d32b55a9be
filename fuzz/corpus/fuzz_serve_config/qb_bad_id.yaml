vsa: qbmove
qbmove: {port: /dev/ttyUSB0, id: 300}
