// SPDX-License-Identifier: MIT
// camera_line_bench: camera_line with its camera pins played by a word_player (instance `camera`); every other
// port is camera_line's own. Test-side only.
`default_nettype none
`include "frame_address.vh"

module camera_line_bench #(
    parameter integer FORMAT          = 1,
    parameter integer SRC_WIDTH       = 640,
    parameter integer SRC_HEIGHT      = 480,
    parameter integer SCALE           = 4,
    parameter integer PROCESSED_FRAME = 0,
    parameter integer PIXELS_PER_WORD = (PROCESSED_FRAME != 0) ? 1 : 3,
    // a frame of 2-byte pixels with the data sheet's blanking and up to twice its lines (the extra-lines fault)
    parameter integer PLAYER_DEPTH    = 2 * (SRC_WIDTH + 144) * (2 * SRC_HEIGHT + 30),
    localparam integer WIDTH  = SRC_WIDTH / SCALE,
    localparam integer HEIGHT = SRC_HEIGHT / SCALE,
    localparam integer AW     = `FRAME_ADDRESS_BITS(WIDTH * HEIGHT, PIXELS_PER_WORD),
    localparam integer CW     = $clog2(WIDTH * HEIGHT + 1),
    localparam integer BW     = $clog2(((WIDTH + 7) / 8) * HEIGHT + 1),
    localparam integer LW     = $clog2(PLAYER_DEPTH + 1)
) (
    input  wire            pclk,
    input  wire            pclk_rst,
    input  wire            play,
    input  wire [LW-1:0]   length,
    output wire            busy,
    input  wire            sys_clk,
    input  wire            sys_rst,
    input  wire [2:0]      color,
    input  wire [AW-1:0]   rd_addr,
    output wire [11:0]     rd_data,
    input  wire            show_processed,
    output wire            result_valid,
    output wire [CW-1:0]   count,
    output wire [2:0]      proximity,
    output wire [7:0]      centroid,
    output wire [8*BW-1:0] histogram
);

    wire       vsync, href;
    wire [7:0] d;

    word_player #(.W(10), .DEPTH(PLAYER_DEPTH), .FILE("camera.hex")) camera (
        .clk(pclk), .play(play), .length(length), .busy(busy), .word({vsync, href, d})
    );

    camera_line #(
        .FORMAT(FORMAT), .SRC_WIDTH(SRC_WIDTH), .SRC_HEIGHT(SRC_HEIGHT), .SCALE(SCALE),
        .PROCESSED_FRAME(PROCESSED_FRAME), .PIXELS_PER_WORD(PIXELS_PER_WORD)
    ) line (
        .pclk(pclk), .pclk_rst(pclk_rst), .vsync(vsync), .href(href), .d(d), .sys_clk(sys_clk), .sys_rst(sys_rst),
        .color(color), .rd_addr(rd_addr), .rd_data(rd_data), .show_processed(show_processed),
        .result_valid(result_valid), .count(count), .proximity(proximity), .centroid(centroid),
        .histogram(histogram)
    );

endmodule

`default_nettype wire
