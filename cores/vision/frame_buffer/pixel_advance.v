// SPDX-License-Identifier: MIT
// pixel_advance: the frame-buffer address STEP pixels after `address`, in the packed format of frame_address.vh.
//
// Combinational: the word part advances by STEP / PIXELS_PER_WORD, the lane by STEP % PIXELS_PER_WORD with a
// carry into the word when it passes the last lane. One adder and one compare: a counter that walks a frame in
// raster order (pixel by pixel, or line by line with STEP = WIDTH) never divides.
//
// Parameters
//   PIXELS_PER_WORD  pixels stored in one memory word (1: the address is the pixel index).
//   AW               address bits.
//   STEP             pixels to advance by (0 .. any).
`default_nettype none

module pixel_advance #(
    parameter integer PIXELS_PER_WORD = 3,
    parameter integer AW              = 17,
    parameter integer STEP            = 1,
    localparam integer LW             = (PIXELS_PER_WORD > 1) ? $clog2(PIXELS_PER_WORD) : 0
) (
    input  wire [AW-1:0] address,
    output wire [AW-1:0] advanced
);

    localparam integer WORD_STEP_I = (STEP / PIXELS_PER_WORD) * (2 ** LW);
    localparam integer LANE_STEP_I = STEP % PIXELS_PER_WORD;
    localparam integer GAP_I       = (2 ** LW) - PIXELS_PER_WORD;  // the unused lane values skipped on a carry
    localparam integer LAST_LANE_I = PIXELS_PER_WORD - 1 - LANE_STEP_I;
    localparam [AW-1:0] STEP_PLAIN = WORD_STEP_I[AW-1:0] + LANE_STEP_I[AW-1:0];
    localparam [AW-1:0] STEP_CARRY = STEP_PLAIN + GAP_I[AW-1:0];
    localparam integer LANE_MASK_I = (2 ** LW) - 1;
    localparam [AW-1:0] LANE_MASK  = LANE_MASK_I[AW-1:0];
    localparam [AW-1:0] LAST_LANE  = LAST_LANE_I[AW-1:0];

    // The lane passes the word's last one when it is above PIXELS_PER_WORD - 1 - LANE_STEP.
    wire carry = (address & LANE_MASK) > LAST_LANE;
    assign advanced = address + (carry ? STEP_CARRY : STEP_PLAIN);

endmodule

`default_nettype wire
