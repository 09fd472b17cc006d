# SPDX-License-Identifier: MIT
"""The closed loop: the apps' RTL under Verilator sees camera frames rendered from a simulated world, and its
GoPiGo3 SPI messages drive a simulated robot (``robobench sim``)."""
