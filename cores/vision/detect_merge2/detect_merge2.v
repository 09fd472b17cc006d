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
// It waits for one result from each camera (left_valid, right_valid, in either order). Each histogram must hold
// from its valid until that camera's next one (camera_line's does: it is a register), so none is stored here.
// Once both have reported, the merge takes eight cycles, one output bin a cycle, then detect_decide's nine; a
// result that arrives during those eight cycles starts the merge again with it (the latest of each camera),
// and one that arrives while detect_decide decides restarts that with the newer merge. If one camera has
// reported and the other has not within TIMEOUT_CYCLES, the missing one counts as an empty frame and
// timed_out is high with that result, in the cycle result_valid is (a dead camera must not stop the robot);
// it holds with the outputs and clears with the next result that had both.
//
// Parameters: WIDTH, HEIGHT (of each camera's frame), PROX_T1..T7, CENTER_SHIFT (detect_decide's), TIMEOUT_CYCLES.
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

    reg             have_left, have_right;  // a result not merged yet, its histogram held at the input
    reg [TW-1:0]    waited;
    reg             merging;
    reg [2:0]       step;                   // the output bin this cycle makes
    reg             merge_timed_out;        // the merge in progress stands in an empty frame for a silent camera
    reg [7*BW-1:0]  building;               // the bins made so far, shifted in from the top (bin 0 lowest)
    reg [CW-1:0]    building_total;
    reg [8*BW-1:0]  merged;                 // the last whole merge, held for detect_decide
    reg [CW-1:0]    total;
    reg             start;
    reg             start_timed_out;        // the result detect_decide works on comes from a timeout
    reg             timed_out_q;            // the last result's flag, held with the outputs

    wire            got_left  = have_left || left_valid;
    wire            got_right = have_right || right_valid;
    wire            timeout   = (got_left ^ got_right) && {{(32 - TW){1'b0}}, waited} >= TIMEOUT_CYCLES;
    // A merge starts when both have reported or on the timeout, and starts again when a result arrives during it.
    wire            begin_merge = merging ? (left_valid || right_valid) : ((got_left && got_right) || timeout);

    // This step's two wide bins, 2 * step and 2 * step + 1: the left camera's for steps 0-3, the right's after;
    // a camera that has not reported gives zeros. (An array, not a part-select at step * 2 * BW, which yosys
    // would make a multiplier.)
    wire [2*BW-1:0] wide_pairs [0:7];
    genvar j;
    generate
        for (j = 0; j < 4; j = j + 1) begin : pair
            assign wide_pairs[j]     = left_histogram[2*j*BW +: 2*BW];
            assign wide_pairs[j + 4] = right_histogram[2*j*BW +: 2*BW];
        end
    endgenerate
    wire            side_got = step[2] ? have_right : have_left;
    wire [2*BW-1:0] this_pair = side_got ? wide_pairs[step] : {(2*BW){1'b0}};
    wire [BW-1:0]   a         = this_pair[BW-1:0];
    wire [BW-1:0]   b         = this_pair[2*BW-1:BW];
    wire [8*BW-1:0] next_building = {(a > b) ? a : b, building};  // whole after the eighth step
    wire [CW-1:0]   next_total    = building_total + {{(CW - BW){1'b0}}, a} + {{(CW - BW){1'b0}}, b};

    always @(posedge clk) begin
        if (rst) begin
            have_left       <= 1'b0;
            have_right      <= 1'b0;
            waited          <= {TW{1'b0}};
            merging         <= 1'b0;
            step            <= 3'd0;
            merge_timed_out <= 1'b0;
            building        <= {(7*BW){1'b0}};
            building_total  <= {CW{1'b0}};
            merged          <= {(8*BW){1'b0}};
            total           <= {CW{1'b0}};
            start           <= 1'b0;
            start_timed_out <= 1'b0;
            timed_out_q     <= 1'b0;
        end else begin
            start      <= 1'b0;
            have_left  <= got_left;
            have_right <= got_right;
            if (begin_merge) begin
                merging         <= 1'b1;
                step            <= 3'd0;
                merge_timed_out <= !(got_left && got_right);
                building_total  <= {CW{1'b0}};
                waited          <= {TW{1'b0}};
            end else if (merging) begin
                building       <= next_building[8*BW-1:BW];
                building_total <= next_total;
                step           <= step + 3'd1;
                if (step == 3'd7) begin  // the last bin: hand the whole merge to detect_decide
                    merging         <= 1'b0;
                    have_left       <= 1'b0;
                    have_right      <= 1'b0;
                    merged          <= next_building;
                    total           <= next_total;
                    start           <= 1'b1;
                    start_timed_out <= merge_timed_out;
                end
            end else begin
                waited <= (got_left || got_right) ? waited + 1'b1 : {TW{1'b0}};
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
