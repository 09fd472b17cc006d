// SPDX-License-Identifier: MIT
// detect_merge2: two side-by-side cameras (no overlap) as one wider camera, in the one-camera format.
//
// The two 8-bin histograms make 16 bins over the wider view (left camera's bins 0-7, then the right's);
// output bin j covers input bins 2j and 2j+1 and holds the larger of the two, so the peak of the output bins
// is the maximum over both histograms, the paper's rule for the unified centroid, and an object at the outer
// edge of either camera lands in bit 0 (left) or bit 7 (right). The peak (of equal maxima the output bin
// nearest the centre), the centred rule (on output bins 3 and 4) and the proximity (of the sum of both counts)
// are detect_decide's, with counts wide enough for two whole frames (no wrap-around at any count).
// A camera that reports twice before the other does once counts with its latest result.
//
// It waits for one result from each camera (left_valid, right_valid, in either order). If one camera has
// reported and the other has not within TIMEOUT_CYCLES, the missing one counts as an empty frame and
// timed_out is high with that result, in the cycle result_valid is (a dead camera must not stop the robot);
// it holds with the outputs and clears with the next result that had both.
//
// Parameters: WIDTH, HEIGHT (of each camera's frame), PROX_T1..T7, CENTER_SHIFT, TIMEOUT_CYCLES.
// Reset (synchronous): nothing pending, outputs zero.
`default_nettype none

module detect_merge2 #(
    parameter integer WIDTH          = 160,
    parameter integer HEIGHT         = 120,
    parameter integer PROX_T1        = WIDTH * HEIGHT / 150,
    parameter integer PROX_T2        = 2 * PROX_T1,
    parameter integer PROX_T3        = 4 * PROX_T1,
    parameter integer PROX_T4        = 8 * PROX_T1,
    parameter integer PROX_T5        = 16 * PROX_T1,
    parameter integer PROX_T6        = 32 * PROX_T1,
    parameter integer PROX_T7        = 64 * PROX_T1,
    parameter integer CENTER_SHIFT   = 3,
    parameter integer TIMEOUT_CYCLES = 1_000_000,
    localparam integer BW  = $clog2(((WIDTH + 7) / 8) * HEIGHT + 1),  // one camera's bin
    localparam integer CW  = $clog2(2 * WIDTH * HEIGHT + 1)
) (
    input  wire            clk,
    input  wire            rst,
    input  wire            left_valid,
    input  wire [8*BW-1:0] left_histogram,
    input  wire            right_valid,
    input  wire [8*BW-1:0] right_histogram,
    output wire            result_valid,
    output wire [CW-1:0]   count,
    output wire [2:0]      proximity,
    output wire [7:0]      centroid,
    output wire            timed_out
);

    localparam integer TW = $clog2(TIMEOUT_CYCLES + 1);

    reg [8*BW-1:0]  left_q, right_q;
    reg             have_left, have_right;
    reg [TW-1:0]    waited;
    reg [8*BW-1:0]  merged;
    reg [CW-1:0]    total;
    reg             start;
    reg             start_timed_out;  // the pending result comes from a timeout
    reg             timed_out_q;      // the last result's flag, held with the outputs

    wire [8*BW-1:0] left_now  = left_valid ? left_histogram : left_q;
    wire [8*BW-1:0] right_now = right_valid ? right_histogram : right_q;
    wire            got_left  = have_left || left_valid;
    wire            got_right = have_right || right_valid;
    wire            timeout   = (got_left ^ got_right) && {{(32 - TW){1'b0}}, waited} >= TIMEOUT_CYCLES;
    wire [8*BW-1:0] pairs;
    wire [CW-1:0]   sums [0:8];  // running sum of the 16 wide bins, two a step: the total of both counts

    // Output bin j: the larger of wide bins 2j and 2j+1; the left camera's for j < 4, the right's after.
    genvar j;
    generate
        assign sums[0] = {CW{1'b0}};
        for (j = 0; j < 8; j = j + 1) begin : pair
            wire [BW-1:0] a, b;
            if (j < 4) begin : left_side
                assign a = got_left ? left_now[(2*j)*BW +: BW] : {BW{1'b0}};
                assign b = got_left ? left_now[(2*j+1)*BW +: BW] : {BW{1'b0}};
            end else begin : right_side
                assign a = got_right ? right_now[(2*(j-4))*BW +: BW] : {BW{1'b0}};
                assign b = got_right ? right_now[(2*(j-4)+1)*BW +: BW] : {BW{1'b0}};
            end
            assign pairs[j*BW +: BW] = (a > b) ? a : b;
            assign sums[j+1] = sums[j] + {{(CW - BW){1'b0}}, a} + {{(CW - BW){1'b0}}, b};
        end
    endgenerate
    wire [CW-1:0]   pair_total = sums[8];

    always @(posedge clk) begin
        if (rst) begin
            left_q          <= {(8*BW){1'b0}};
            right_q         <= {(8*BW){1'b0}};
            have_left       <= 1'b0;
            have_right      <= 1'b0;
            waited          <= {TW{1'b0}};
            merged          <= {(8*BW){1'b0}};
            total           <= {CW{1'b0}};
            start           <= 1'b0;
            start_timed_out <= 1'b0;
            timed_out_q     <= 1'b0;
        end else begin
            start <= 1'b0;
            if (left_valid) left_q <= left_histogram;
            if (right_valid) right_q <= right_histogram;
            if ((got_left && got_right) || timeout) begin
                merged          <= pairs;
                total           <= pair_total;
                start           <= 1'b1;
                start_timed_out <= !(got_left && got_right);
                have_left       <= 1'b0;
                have_right      <= 1'b0;
                waited          <= {TW{1'b0}};
            end else begin
                have_left  <= got_left;
                have_right <= got_right;
                waited     <= (got_left || got_right) ? waited + 1'b1 : {TW{1'b0}};
            end
            if (result_valid) timed_out_q <= start_timed_out;
        end
    end

    assign timed_out = result_valid ? start_timed_out : timed_out_q;

    detect_decide #(
        .BW(BW), .CW(CW), .PROX_T1(PROX_T1), .PROX_T2(PROX_T2), .PROX_T3(PROX_T3), .PROX_T4(PROX_T4),
        .PROX_T5(PROX_T5), .PROX_T6(PROX_T6), .PROX_T7(PROX_T7), .CENTER_SHIFT(CENTER_SHIFT)
    ) decide (
        .clk(clk), .rst(rst), .start(start), .cancel(1'b0), .histogram(merged), .total(total),
        .result_valid(result_valid), .count(count), .proximity(proximity), .centroid(centroid)
    );

endmodule

`default_nettype wire
