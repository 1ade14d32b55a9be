"""A minimal RFC 6455 client over a raw socket (no third-party package): enough to test
the dashboard server with malformed, oversized and vanishing clients."""
import base64
import json
import os
import socket
import struct


class HandshakeRefused(Exception):
    def __init__(self, status, body):
        super().__init__(f"handshake refused: {status}")
        self.status = status
        self.body = body


class WS:
    def __init__(self, port, path="/ws", timeout=5.0):
        self.sock = socket.create_connection(("127.0.0.1", port), timeout=timeout)
        key = base64.b64encode(os.urandom(16)).decode()
        self.sock.sendall((f"GET {path} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nUpgrade: websocket\r\n"
                           f"Connection: Upgrade\r\nSec-WebSocket-Key: {key}\r\n"
                           "Sec-WebSocket-Version: 13\r\n\r\n").encode())
        head = b""
        while b"\r\n\r\n" not in head:
            chunk = self.sock.recv(4096)
            if not chunk:
                raise HandshakeRefused(0, b"")
            head += chunk
        header, self.pending = head.split(b"\r\n\r\n", 1)
        status = int(header.split(b" ")[1])
        if status != 101:
            raise HandshakeRefused(status, self.pending)

    def _read(self, n):
        while len(self.pending) < n:
            chunk = self.sock.recv(65536)
            if not chunk:
                raise ConnectionError("closed by the server")
            self.pending += chunk
        out, self.pending = self.pending[:n], self.pending[n:]
        return out

    def send_frame(self, payload, opcode=1):
        if isinstance(payload, str):
            payload = payload.encode()
        mask = os.urandom(4)
        n = len(payload)
        head = bytes([0x80 | opcode])
        if n < 126:
            head += bytes([0x80 | n])
        elif n < 65536:
            head += bytes([0x80 | 126]) + struct.pack(">H", n)
        else:
            head += bytes([0x80 | 127]) + struct.pack(">Q", n)
        masked = bytes(b ^ mask[i % 4] for i, b in enumerate(payload))
        self.sock.sendall(head + mask + masked)

    def send(self, obj):
        self.send_frame(obj if isinstance(obj, str) else json.dumps(obj))

    def recv_frame(self):
        """(opcode, payload) of the next whole message (continuations joined)."""
        data, first_op = b"", None
        while True:
            b0, b1 = self._read(2)
            op, fin, n = b0 & 0x0F, b0 & 0x80, b1 & 0x7F
            if n == 126:
                n = struct.unpack(">H", self._read(2))[0]
            elif n == 127:
                n = struct.unpack(">Q", self._read(8))[0]
            payload = self._read(n)
            if op == 9:  # ping: answer, keep reading
                self.send_frame(payload, 10)
                continue
            if op == 8:
                return 8, payload
            if first_op is None:
                first_op = op
            data += payload
            if fin:
                return first_op, data

    def recv(self, kind=None, limit=2000):
        """The next JSON message (of `type` kind when given)."""
        for _ in range(limit):
            op, payload = self.recv_frame()
            if op == 8:
                raise ConnectionError("close frame %r" % payload)
            m = json.loads(payload)
            if kind is None or m.get("type") == kind:
                return m
        raise AssertionError(f"no {kind} message in {limit}")

    def close(self):
        try:
            self.send_frame(struct.pack(">H", 1000), 8)
        except OSError:
            pass
        self.sock.close()
