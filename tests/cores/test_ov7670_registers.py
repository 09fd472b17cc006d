# SPDX-License-Identifier: MIT
"""The OV7670 register table against the sensor's references, not against itself: the register addresses, bit
meanings and values below are the Linux kernel's OV7670 driver's (drivers/media/i2c/ov7670.c: its REG_* and bit
defines, its ov7670_fmt_rgb444 table and the window arithmetic of its ov7670_set_hw), which follow the OmniVision
data sheet. What matters to the cores: RGB444 in the xR GB byte order camera_line unpacks, VGA without scaling
(640x480, which camera_line then scales), and PCLK = XCLK (the timing camera_line and the player assume)."""

from __future__ import annotations

import importlib.util

from repository import REPOSITORY

# From the Linux driver.
REG_CLKRC, CLK_EXT, CLK_SCALE = 0x11, 0x40, 0x3F
REG_COM7, COM7_RESET, COM7_RGB, COM7_FORMAT_BITS = 0x12, 0x80, 0x04, 0x38  # QCIF 0x08, QVGA 0x10, CIF 0x20
REG_COM3, COM3_SCALEEN, COM3_DCWEN = 0x0C, 0x08, 0x04
REG_COM14, COM14_DCWEN = 0x3E, 0x10
REG_RGB444, R444_ENABLE, R444_RGBX = 0x8C, 0x02, 0x01  # RGBX clear: "xxxxrrrr ggggbbbb"
REG_COM15, COM15_RGB565, COM15_RGB555, COM15_RANGES = 0x40, 0x10, 0x30, (0x80, 0xC0)  # R01FE, R00FF
REG_HSTART, REG_HSTOP, REG_HREF, REG_VSTART, REG_VSTOP, REG_VREF = 0x17, 0x18, 0x32, 0x19, 0x1A, 0x03
RGB444_MATRIX = {0x4F: 0xB3, 0x50: 0xB3, 0x51: 0x00, 0x52: 0x3D, 0x53: 0xA7, 0x54: 0xE4}  # ov7670_fmt_rgb444
LINE_CLOCKS = 784  # the driver's wrap of hstop - hstart


def final_values() -> dict[int, int]:
    """Each register's value once the table is written in order (the reset entry first)."""
    spec = importlib.util.spec_from_file_location("ov7670_regs", REPOSITORY / "cores" / "vision" / "ov7670_config"
                                                  / "ov7670_regs.py")
    table = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(table)
    assert table.REGISTERS[0][:2] == (REG_COM7, COM7_RESET), "the soft reset comes first"
    return {address: value for address, value, _ in table.REGISTERS[1:]}


def test_the_output_is_rgb444_in_the_xr_gb_order() -> None:
    values = final_values()
    assert values[REG_COM7] & 0x05 == COM7_RGB, "COM7: RGB (bits 0 and 2 are the output format)"
    assert values[REG_RGB444] & (R444_ENABLE | R444_RGBX) == R444_ENABLE, "RGB444 on, the empty nibble first"
    assert values[REG_COM15] & COM15_RGB555 == COM15_RGB565, "COM15: the RGB565 base RGB444 takes (the driver's)"
    assert values[REG_COM15] & 0xC0 in COM15_RANGES, "COM15: an output range the data sheet defines"
    assert {a: values[a] for a in RGB444_MATRIX} == RGB444_MATRIX, "the driver's RGB444 colour matrix"


def test_vga_without_scaling_and_pclk_from_xclk() -> None:
    values = final_values()
    assert values[REG_COM7] & COM7_FORMAT_BITS == 0, "COM7: VGA, not QVGA, CIF or QCIF"
    assert values[REG_COM3] & (COM3_SCALEEN | COM3_DCWEN) == 0, "COM3: no scaling, no downsampling"
    assert values[REG_COM14] & COM14_DCWEN == 0, "COM14: no PCLK divider for scaling"
    assert values[REG_CLKRC] & CLK_EXT and values[REG_CLKRC] & CLK_SCALE == 0, "CLKRC: XCLK directly"


def test_the_window_is_640_by_480() -> None:
    """The window registers by the driver's ov7670_set_hw: 3 low bits of hstart and hstop in HREF, 2 of vstart and
    vstop in VREF; the line wraps at 784 clocks."""
    values = final_values()
    hstart = values[REG_HSTART] << 3 | (values[REG_HREF] & 0x07)
    hstop = values[REG_HSTOP] << 3 | (values[REG_HREF] >> 3 & 0x07)
    vstart = values[REG_VSTART] << 2 | (values[REG_VREF] & 0x03)
    vstop = values[REG_VSTOP] << 2 | (values[REG_VREF] >> 2 & 0x03)
    assert ((hstop - hstart) % LINE_CLOCKS, vstop - vstart) == (640, 480), (hstart, hstop, vstart, vstop)
