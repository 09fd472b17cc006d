// SPDX-License-Identifier: MIT
// pixel_pass: does an RGB444 pixel have the selected color? The one color rule of the library:
// color_detect counts with it, and the display draws the filtered view with it from the original
// pixel at read-out, so the library needs no second ("processed") frame buffer (camera_line's
// PROCESSED_FRAME builds one for the paper's architecture, with this same rule).
//
// color = {red, green, blue} selects channels: 3'b100 red, 3'b010 green, 3'b001 blue,
// 3'b110 yellow, 3'b101 magenta, 3'b011 cyan, 3'b111 white, 3'b000 off (nothing passes).
// A pixel passes when every selected channel is >= HIGH and every other channel is <= LOW.
//
// Parameters
//   HIGH  lowest 4-bit level of a selected channel.
//   LOW   highest 4-bit level of an unselected channel: 0 <= LOW < HIGH <= 15.
//
// Combinational (a function of its inputs); the modules that use it register its result.
`default_nettype none

module pixel_pass #(
    parameter integer HIGH = 10,
    parameter integer LOW  = 5
) (
    input  wire [11:0] rgb,    // {r[3:0], g[3:0], b[3:0]}
    input  wire [2:0]  color,  // {red, green, blue}
    output wire        pass
);

    generate
        if (LOW < 0 || LOW >= HIGH || HIGH > 15) begin : levels_out_of_range
            $error("pixel_pass: needs 0 <= LOW < HIGH <= 15");
        end
    endgenerate

    wire [3:0] red   = rgb[11:8];
    wire [3:0] green = rgb[7:4];
    wire [3:0] blue  = rgb[3:0];

    wire red_ok   = color[2] ? (red   >= HIGH[3:0]) : (red   <= LOW[3:0]);
    wire green_ok = color[1] ? (green >= HIGH[3:0]) : (green <= LOW[3:0]);
    wire blue_ok  = color[0] ? (blue  >= HIGH[3:0]) : (blue  <= LOW[3:0]);

    assign pass = (color != 3'b000) && red_ok && green_ok && blue_ok;

endmodule

`default_nettype wire
