// SPDX-License-Identifier: MIT
// color_detect: finds one object of a chosen color in the pixel stream, with no frame buffer.
//
// Per frame it counts the pixels that pass pixel_pass, histograms them over 8 vertical bins of equal
// width (bin k holds columns k*WIDTH/8 .. (k+1)*WIDTH/8-1, integer division), and after the frame's
// last pixel (pix_eof) decides with detect_decide (8 cycles of scanning) and reports:
//   proximity  0 .. 7: the number of thresholds PROX_T1 <= ... <= PROX_T7 the count reaches
//              (0 = no object: fewer than PROX_T1 pixels).
//   centroid   one-hot, bit k = bin k, bit 0 the leftmost (smallest x): the most populated bin; of
//              equal bins the one nearest the centre (order 3 4 2 5 1 6 0 7), so an object filling the
//              view is centred. Centred: when that bin is 3 or 4 and |h3 - h4| <= (h3 + h4) >>
//              CENTER_SHIFT, bits 3 and 4 are both set. No object: all zero.
//   count      passed pixels in the frame, wide enough for WIDTH*HEIGHT (never wraps).
// result_valid rises on the 10th clock edge after the one that samples pix_eof; centroid, proximity, count
// then hold until the next result. histogram (bin k in bits [k*BW +: BW]) is the live per-bin count:
// read it at result_valid (it holds until the next frame's first pixel).
// A frame restarts at every pix_sof, so a frame cut short (no pix_eof) gives no result; a pix_sof
// during the scan abandons it.
//
// Parameters
//   WIDTH, HEIGHT  frame size in pixels (pix_x < WIDTH).
//   HIGH, LOW      pixel_pass thresholds.
//   PROX_T1..T7    proximity thresholds in pixels (detect_decide's); defaults scale with the frame:
//                  WIDTH*HEIGHT/150, doubling (128, 256, ... 8192 at 160x120, as published).
//   CENTER_SHIFT   tolerance of the centred rule, as a right shift of h3 + h4 (3: 1/8; detect_decide's).
//
// Reset: synchronous; clears the counts, the scan and the outputs (centroid 0, proximity 0).
`default_nettype none

module color_detect #(
    parameter integer WIDTH        = 160,
    parameter integer HEIGHT       = 120,
    parameter integer HIGH         = 10,
    parameter integer LOW          = 5,
    parameter integer PROX_T1      = WIDTH * HEIGHT / 150,
    parameter integer PROX_T2      = 2 * PROX_T1,
    parameter integer PROX_T3      = 4 * PROX_T1,
    parameter integer PROX_T4      = 8 * PROX_T1,
    parameter integer PROX_T5      = 16 * PROX_T1,
    parameter integer PROX_T6      = 32 * PROX_T1,
    parameter integer PROX_T7      = 64 * PROX_T1,
    parameter integer CENTER_SHIFT = 3,
    localparam integer XW = $clog2(WIDTH),
    localparam integer CW = $clog2(WIDTH * HEIGHT + 1),
    localparam integer BW = $clog2(((WIDTH + 7) / 8) * HEIGHT + 1)
) (
    input  wire            clk,
    input  wire            rst,
    input  wire [2:0]      color,      // pixel_pass color select {red, green, blue}
    input  wire            pix_valid,
    input  wire [XW-1:0]   pix_x,
    input  wire [11:0]     pix_rgb,
    input  wire            pix_sof,    // with the first pixel of a frame
    input  wire            pix_eof,    // with the last pixel of a frame
    output wire            result_valid,
    output wire [CW-1:0]   count,
    output wire [2:0]      proximity,
    output wire [7:0]      centroid,
    output wire [8*BW-1:0] histogram
);

    // Stage 1: classify the pixel and find its bin.
    wire pass_now;
    pixel_pass #(.HIGH(HIGH), .LOW(LOW)) classify (.rgb(pix_rgb), .color(color), .pass(pass_now));

    reg [2:0] bin_now;
    integer edge_k;
    always @(*) begin
        bin_now = 3'd0;
        for (edge_k = 1; edge_k < 8; edge_k = edge_k + 1)
            if ({{(32 - XW){1'b0}}, pix_x} >= (edge_k * WIDTH) / 8) bin_now = bin_now + 3'd1;
    end

    reg       s1_valid, s1_pass, s1_sof, s1_eof;
    reg [2:0] s1_bin;
    always @(posedge clk) begin
        if (rst) begin
            s1_valid <= 1'b0;
            s1_pass  <= 1'b0;
            s1_sof   <= 1'b0;
            s1_eof   <= 1'b0;
            s1_bin   <= 3'd0;
        end else begin
            s1_valid <= pix_valid;
            s1_pass  <= pix_valid && pass_now;
            s1_sof   <= pix_valid && pix_sof;
            s1_eof   <= pix_valid && pix_eof;
            s1_bin   <= bin_now;
        end
    end

    // Stage 2: accumulate; after the frame's last pixel, decide (the counts hold until the next frame).
    reg [CW-1:0] acc_count;
    reg [BW-1:0] acc_bin [0:7];

    genvar g;
    generate
        for (g = 0; g < 8; g = g + 1) begin : flat
            assign histogram[g*BW +: BW] = acc_bin[g];
        end
    endgenerate

    integer k;
    always @(posedge clk) begin
        if (rst) begin
            acc_count <= {CW{1'b0}};
            for (k = 0; k < 8; k = k + 1) acc_bin[k] <= {BW{1'b0}};
        end else if (s1_valid) begin
            if (s1_sof) begin
                acc_count <= {{(CW - 1){1'b0}}, s1_pass};
                for (k = 0; k < 8; k = k + 1)
                    acc_bin[k] <= {{(BW - 1){1'b0}}, s1_pass && (s1_bin == k[2:0])};
            end else if (s1_pass) begin
                acc_count       <= acc_count + 1'b1;
                acc_bin[s1_bin] <= acc_bin[s1_bin] + 1'b1;
            end
        end
    end

    // Starts on the edge that adds the last pixel, so the scan sees the complete counts.
    detect_decide #(
        .BW(BW), .CW(CW), .PROX_T1(PROX_T1), .PROX_T2(PROX_T2), .PROX_T3(PROX_T3), .PROX_T4(PROX_T4),
        .PROX_T5(PROX_T5), .PROX_T6(PROX_T6), .PROX_T7(PROX_T7), .CENTER_SHIFT(CENTER_SHIFT)
    ) decide (
        .clk(clk), .rst(rst), .start(s1_valid && s1_eof), .cancel(s1_valid && s1_sof && !s1_eof),
        .histogram(histogram), .total(acc_count),
        .result_valid(result_valid), .count(count), .proximity(proximity), .centroid(centroid)
    );

endmodule

`default_nettype wire
