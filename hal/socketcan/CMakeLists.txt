# SocketCAN driver (Linux): added with its seams below.
