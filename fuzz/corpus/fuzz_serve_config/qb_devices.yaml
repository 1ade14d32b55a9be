vsa: qbmove
qbmove: {port: /dev/ttyUSB0, id: 3, excite: true}
hand: softhand
softhand: {port: /dev/ttyUSB1, baud: 460800}
