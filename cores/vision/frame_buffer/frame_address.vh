// SPDX-License-Identifier: MIT
// The frame buffer's address format, shared by its writers and readers (frame_buffer, ov7670_capture, vga).
//
// With PIXELS_PER_WORD = P, pixel p (p = y * WIDTH + x) is lane p % P of word p / P, and its address is
// {word, lane}: the lane in the low $clog2(P) bits (lane values P .. 2**$clog2(P) - 1 are never used), the word
// above. P = 1 is the plain pixel index. Addresses are made by counting (pixel_advance), so no one divides by P.
`ifndef FRAME_ADDRESS_VH
`define FRAME_ADDRESS_VH

// Address bits for a frame of `pixels` pixels stored `per_word` to a word.
`define FRAME_ADDRESS_BITS(pixels, per_word) \
    ($clog2(((pixels) + (per_word) - 1) / (per_word)) + (((per_word) > 1) ? $clog2(per_word) : 0))

`endif
