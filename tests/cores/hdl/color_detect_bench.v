// SPDX-License-Identifier: MIT
// color_detect_bench: color_detect with its pixel stream played by a word_player (instance `stream`, words
// {pix_valid, pix_sof, pix_eof, pix_x, pix_rgb} from stream.hex, on the falling edges of clk); every other port is
// color_detect's own. WIDTH and HEIGHT are passed on; the pixel rule and the thresholds keep color_detect's own
// defaults (which the bench checks against the model's) unless GIVEN is 1, when HIGH .. CENTER_SHIFT are passed on
// too. Test-side only.
`default_nettype none

module color_detect_bench #(
    parameter integer WIDTH        = 160,
    parameter integer HEIGHT       = 120,
    parameter integer GIVEN        = 0,
    parameter integer HIGH         = 0,
    parameter integer LOW          = 0,
    parameter integer PROX_T1      = 0,
    parameter integer PROX_T2      = 0,
    parameter integer PROX_T3      = 0,
    parameter integer PROX_T4      = 0,
    parameter integer PROX_T5      = 0,
    parameter integer PROX_T6      = 0,
    parameter integer PROX_T7      = 0,
    parameter integer CENTER_SHIFT = 0,
    parameter integer STREAM_DEPTH = 3 * WIDTH * HEIGHT,  // two frames, their idle cycles and a gap between them
    localparam integer XW = $clog2(WIDTH),
    localparam integer CW = $clog2(WIDTH * HEIGHT + 1),
    localparam integer BW = $clog2(((WIDTH + 7) / 8) * HEIGHT + 1),
    localparam integer LW = $clog2(STREAM_DEPTH + 1)
) (
    input  wire            clk,
    input  wire            rst,
    input  wire [2:0]      color,
    input  wire            play,
    input  wire [LW-1:0]   length,
    output wire            busy,
    output wire            result_valid,
    output wire [CW-1:0]   count,
    output wire [2:0]      proximity,
    output wire [7:0]      centroid,
    output wire [8*BW-1:0] histogram
);

    wire          pix_valid, pix_sof, pix_eof;
    wire [XW-1:0] pix_x;
    wire [11:0]   pix_rgb;

`define COLOR_DETECT_PORTS \
        .clk(clk), .rst(rst), .color(color), .pix_valid(pix_valid), .pix_x(pix_x), .pix_rgb(pix_rgb), \
        .pix_sof(pix_sof), .pix_eof(pix_eof), .result_valid(result_valid), .count(count), .proximity(proximity), \
        .centroid(centroid), .histogram(histogram)

    word_player #(.W(3 + XW + 12), .DEPTH(STREAM_DEPTH), .FILE("stream.hex")) stream (
        .clk(clk), .play(play), .length(length), .busy(busy), .word({pix_valid, pix_sof, pix_eof, pix_x, pix_rgb})
    );

    generate
        if (GIVEN != 0) begin : given
            color_detect #(
                .WIDTH(WIDTH), .HEIGHT(HEIGHT), .HIGH(HIGH), .LOW(LOW), .PROX_T1(PROX_T1), .PROX_T2(PROX_T2),
                .PROX_T3(PROX_T3), .PROX_T4(PROX_T4), .PROX_T5(PROX_T5), .PROX_T6(PROX_T6), .PROX_T7(PROX_T7),
                .CENTER_SHIFT(CENTER_SHIFT)
            ) dut (`COLOR_DETECT_PORTS);
        end else begin : defaults
            color_detect #(.WIDTH(WIDTH), .HEIGHT(HEIGHT)) dut (`COLOR_DETECT_PORTS);
        end
    endgenerate

endmodule

`undef COLOR_DETECT_PORTS

`default_nettype wire
