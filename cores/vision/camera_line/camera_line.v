// SPDX-License-Identifier: MIT
// camera_line: one camera's whole line: OV7670 capture -> frame buffer (for display) and color_detect
// on the stream, with the results carried into the system clock domain.
//
// PROCESSED_FRAME = 1 adds the published designs' second buffer: the "processed" frame, each pixel as captured
// when it passes pixel_pass for the selected color, else black; rd_data reads it while show_processed is high,
// the original otherwise. The library's own configuration (0) needs none, and ignores show_processed: the
// display computes that view from the original at read-out. The option exists to compare toolchains on the
// paper's architecture, and stores a pixel a word as the published designs do (PIXELS_PER_WORD defaults to 1 with
// it, to 3 without: frame_buffer packs three 12-bit pixels a 36-bit word, which fills the block RAM).
//
// Clock domains: capture, detection and the frame buffer's write port run on the camera's pclk; the
// frame buffer's read port, the color select and the results are in the system domain (sys_clk). The
// color select crosses into pclk as one word through pulse_data_sync (sent when it changes: it changes by
// hand, held far longer than the crossing's 4 pclk edges) and takes effect while VSYNC is high, between two
// frames, so every frame is detected with one color, the old or the new; the results cross the same way, as
// they hold for a whole frame.
//
// Parameters: FORMAT, SRC_WIDTH, SRC_HEIGHT, SCALE (ov7670_capture); HIGH, LOW, PROX_T1..T7,
// CENTER_SHIFT (color_detect); PROCESSED_FRAME (0 or 1); PIXELS_PER_WORD (frame_buffer; rd_addr is in its format).
// The frame is SRC_WIDTH/SCALE x SRC_HEIGHT/SCALE.
// Resets: pclk_rst (synchronous to pclk) for capture and detection, sys_rst for the system side.
`default_nettype none
`include "frame_address.vh"

module camera_line #(
    parameter integer FORMAT       = 1,
    parameter integer SRC_WIDTH    = 640,
    parameter integer SRC_HEIGHT   = 480,
    parameter integer SCALE        = 4,
    parameter integer HIGH         = 10,
    parameter integer LOW          = 5,
    parameter integer PROX_T1      = (SRC_WIDTH / SCALE) * (SRC_HEIGHT / SCALE) / 150,
    parameter integer PROX_T2      = 2 * PROX_T1,
    parameter integer PROX_T3      = 4 * PROX_T1,
    parameter integer PROX_T4      = 8 * PROX_T1,
    parameter integer PROX_T5      = 16 * PROX_T1,
    parameter integer PROX_T6      = 32 * PROX_T1,
    parameter integer PROX_T7      = 64 * PROX_T1,
    parameter integer CENTER_SHIFT = 3,
    parameter integer PROCESSED_FRAME = 0,
    parameter integer PIXELS_PER_WORD = (PROCESSED_FRAME != 0) ? 1 : 3,
    localparam integer WIDTH  = SRC_WIDTH / SCALE,
    localparam integer HEIGHT = SRC_HEIGHT / SCALE,
    localparam integer AW     = `FRAME_ADDRESS_BITS(WIDTH * HEIGHT, PIXELS_PER_WORD),
    localparam integer CW     = $clog2(WIDTH * HEIGHT + 1),
    localparam integer BW     = $clog2(((WIDTH + 7) / 8) * HEIGHT + 1)
) (
    input  wire            pclk,
    input  wire            pclk_rst,
    input  wire            vsync,
    input  wire            href,
    input  wire [7:0]      d,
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

    generate
        if (PROCESSED_FRAME != 0 && PROCESSED_FRAME != 1) begin : processed_frame_not_a_flag
            $error("camera_line: PROCESSED_FRAME is 0 or 1");
        end
    endgenerate

    localparam integer XW = $clog2(WIDTH);
    localparam integer YW = $clog2(HEIGHT);
    localparam integer RESULT_BITS = 8 * BW + CW + 3 + 8;

    wire          pix_valid, pix_sof, pix_eof;
    wire [XW-1:0] pix_x;
    wire [YW-1:0] pix_y;
    wire [11:0]   pix_rgb;
    wire [AW-1:0] pix_addr;

    ov7670_capture #(
        .FORMAT(FORMAT), .SRC_WIDTH(SRC_WIDTH), .SRC_HEIGHT(SRC_HEIGHT), .SCALE(SCALE),
        .PIXELS_PER_WORD(PIXELS_PER_WORD)
    ) capture (
        .pclk(pclk), .rst(pclk_rst), .vsync(vsync), .href(href), .d(d),
        .pix_valid(pix_valid), .pix_x(pix_x), .pix_y(pix_y), .pix_rgb(pix_rgb),
        .pix_sof(pix_sof), .pix_eof(pix_eof), .pix_addr(pix_addr)
    );

    wire [11:0] original;
    frame_buffer #(.WIDTH(WIDTH), .HEIGHT(HEIGHT), .BITS(12), .PIXELS_PER_WORD(PIXELS_PER_WORD)) buffer (
        .wr_clk(pclk), .wr_en(pix_valid), .wr_addr(pix_addr), .wr_data(pix_rgb),
        .rd_clk(sys_clk), .rd_addr(rd_addr), .rd_data(original)
    );

    reg  [2:0] color_sent;  // the select as last sent into pclk
    wire       color_arrived;
    wire [2:0] color_word;
    always @(posedge sys_clk) color_sent <= sys_rst ? 3'd0 : color;
    pulse_data_sync #(.BITS(3)) color_crossing (
        .src_clk(sys_clk), .src_rst(sys_rst), .src_valid(!sys_rst && color != color_sent), .src_data(color),
        .dst_clk(pclk), .dst_rst(pclk_rst), .dst_valid(color_arrived), .dst_data(color_word)
    );

    reg [2:0] color_next, color_pclk;  // the select received, and the one the current frame uses
    always @(posedge pclk) begin
        if (pclk_rst) begin
            color_next <= 3'd0;
            color_pclk <= 3'd0;
        end else begin
            if (color_arrived) color_next <= color_word;
            if (vsync) color_pclk <= color_arrived ? color_word : color_next;
        end
    end

    wire            found_valid;
    wire [CW-1:0]   found_count;
    wire [2:0]      found_proximity;
    wire [7:0]      found_centroid;
    wire [8*BW-1:0] found_histogram;

    color_detect #(
        .WIDTH(WIDTH), .HEIGHT(HEIGHT), .HIGH(HIGH), .LOW(LOW),
        .PROX_T1(PROX_T1), .PROX_T2(PROX_T2), .PROX_T3(PROX_T3), .PROX_T4(PROX_T4),
        .PROX_T5(PROX_T5), .PROX_T6(PROX_T6), .PROX_T7(PROX_T7), .CENTER_SHIFT(CENTER_SHIFT)
    ) detect (
        .clk(pclk), .rst(pclk_rst), .color(color_pclk),
        .pix_valid(pix_valid), .pix_x(pix_x), .pix_rgb(pix_rgb), .pix_sof(pix_sof), .pix_eof(pix_eof),
        .result_valid(found_valid), .count(found_count), .proximity(found_proximity),
        .centroid(found_centroid), .histogram(found_histogram)
    );

    generate
        if (PROCESSED_FRAME != 0) begin : processed
            wire        passes;
            wire [11:0] word;
            pixel_pass #(.HIGH(HIGH), .LOW(LOW)) rule (.rgb(pix_rgb), .color(color_pclk), .pass(passes));
            frame_buffer #(.WIDTH(WIDTH), .HEIGHT(HEIGHT), .BITS(12), .PIXELS_PER_WORD(PIXELS_PER_WORD)) buffer (
                .wr_clk(pclk), .wr_en(pix_valid), .wr_addr(pix_addr), .wr_data(passes ? pix_rgb : 12'h000),
                .rd_clk(sys_clk), .rd_addr(rd_addr), .rd_data(word)
            );
            assign rd_data = show_processed ? word : original;
        end else begin : original_only
            assign rd_data = original;
            wire unused_show = show_processed;
        end
    endgenerate

    pulse_data_sync #(.BITS(RESULT_BITS)) results (
        .src_clk(pclk), .src_rst(pclk_rst), .src_valid(found_valid),
        .src_data({found_histogram, found_count, found_proximity, found_centroid}),
        .dst_clk(sys_clk), .dst_rst(sys_rst), .dst_valid(result_valid),
        .dst_data({histogram, count, proximity, centroid})
    );

    // pix_y is part of the stream for other users; this line addresses the buffer by pix_addr.
    wire unused_y = ^pix_y;

endmodule

`default_nettype wire
