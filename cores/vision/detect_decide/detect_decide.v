// SPDX-License-Identifier: MIT
// detect_decide: from an 8-bin histogram and its total to the centroid and proximity, the decision
// shared by color_detect (one camera) and detect_merge2 (two).
//
// On start it scans the bins centre out (3 4 2 5 1 6 0 7, one per cycle) for the most populated, so of
// equal bins the one nearest the centre wins, then on the 9th cycle after start pulses result_valid with:
//   proximity  the number of thresholds PROX_T1 <= ... <= PROX_T7 that total reaches (0: no object),
//   centroid   one-hot, bit k = bin k (bit 0 leftmost); bits 3 and 4 both when the peak is bin 3 or 4 and
//              |h3 - h4| <= (h3 + h4) >> CENTER_SHIFT (centred); zero when proximity is 0,
//   count      total.
// histogram and total must hold still from start to result_valid; cancel drops a scan in progress.
//
// Parameters: BW (bits per bin), CW (bits of the total), PROX_T1..T7 (1 <= PROX_T1 <= ... <= PROX_T7 < 2**CW),
// CENTER_SHIFT (0 .. CW).
// Reset (synchronous): no scan, outputs zero.
`default_nettype none

module detect_decide #(
    parameter integer BW           = 12,
    parameter integer CW           = 15,
    parameter integer PROX_T1      = 128,
    parameter integer PROX_T2      = 2 * PROX_T1,
    parameter integer PROX_T3      = 4 * PROX_T1,
    parameter integer PROX_T4      = 8 * PROX_T1,
    parameter integer PROX_T5      = 16 * PROX_T1,
    parameter integer PROX_T6      = 32 * PROX_T1,
    parameter integer PROX_T7      = 64 * PROX_T1,
    parameter integer CENTER_SHIFT = 3
) (
    input  wire            clk,
    input  wire            rst,
    input  wire            start,
    input  wire            cancel,
    input  wire [8*BW-1:0] histogram,  // bin k in bits [k*BW +: BW]
    input  wire [CW-1:0]   total,
    output reg             result_valid,
    output reg  [CW-1:0]   count,
    output reg  [2:0]      proximity,
    output reg  [7:0]      centroid
);

    generate
        if (PROX_T1 < 1) begin : t1_out_of_range
            $error("detect_decide: PROX_T1 must be at least 1");
        end
        if (PROX_T2 < PROX_T1) begin : t2_out_of_order
            $error("detect_decide: PROX_T2 must be at least PROX_T1");
        end
        if (PROX_T3 < PROX_T2) begin : t3_out_of_order
            $error("detect_decide: PROX_T3 must be at least PROX_T2");
        end
        if (PROX_T4 < PROX_T3) begin : t4_out_of_order
            $error("detect_decide: PROX_T4 must be at least PROX_T3");
        end
        if (PROX_T5 < PROX_T4) begin : t5_out_of_order
            $error("detect_decide: PROX_T5 must be at least PROX_T4");
        end
        if (PROX_T6 < PROX_T5) begin : t6_out_of_order
            $error("detect_decide: PROX_T6 must be at least PROX_T5");
        end
        if (PROX_T7 < PROX_T6) begin : t7_out_of_order
            $error("detect_decide: PROX_T7 must be at least PROX_T6");
        end
        if (PROX_T7 >= (1 << CW)) begin : t7_out_of_range
            $error("detect_decide: PROX_T7 must be under 2**CW (the total's width)");
        end
        if (CENTER_SHIFT < 0 || CENTER_SHIFT > CW) begin : center_shift_out_of_range
            $error("detect_decide: CENTER_SHIFT must be 0 .. CW");
        end
    endgenerate

    reg          scanning;
    reg [3:0]    scan_k;       // 0..7 scanning, 8 deciding
    reg [2:0]    scan_bin;     // the bin scan_k visits
    reg [2:0]    peak_bin;
    reg [BW-1:0] peak_value;

    always @(*) begin
        case (scan_k[2:0])
            3'd0: scan_bin = 3'd3;
            3'd1: scan_bin = 3'd4;
            3'd2: scan_bin = 3'd2;
            3'd3: scan_bin = 3'd5;
            3'd4: scan_bin = 3'd1;
            3'd5: scan_bin = 3'd6;
            3'd6: scan_bin = 3'd0;
            default: scan_bin = 3'd7;
        endcase
    end

    wire [BW-1:0] visited  = histogram[scan_bin*BW +: BW];
    wire [BW-1:0] h3       = histogram[3*BW +: BW];
    wire [BW-1:0] h4       = histogram[4*BW +: BW];
    wire [BW:0]   h34_sum  = {1'b0, h3} + {1'b0, h4};
    wire [BW-1:0] h34_diff = (h3 > h4) ? h3 - h4 : h4 - h3;
    wire          centred  = (peak_bin == 3'd3 || peak_bin == 3'd4) &&
                             ({1'b0, h34_diff} <= (h34_sum >> CENTER_SHIFT));
    wire [31:0]   total32  = {{(32 - CW){1'b0}}, total};
    wire [2:0]    level    = {2'b00, total32 >= PROX_T1} + {2'b00, total32 >= PROX_T2} +
                             {2'b00, total32 >= PROX_T3} + {2'b00, total32 >= PROX_T4} +
                             {2'b00, total32 >= PROX_T5} + {2'b00, total32 >= PROX_T6} +
                             {2'b00, total32 >= PROX_T7};

    always @(posedge clk) begin
        if (rst) begin
            scanning     <= 1'b0;
            scan_k       <= 4'd0;
            peak_bin     <= 3'd0;
            peak_value   <= {BW{1'b0}};
            result_valid <= 1'b0;
            count        <= {CW{1'b0}};
            proximity    <= 3'd0;
            centroid     <= 8'd0;
        end else begin
            result_valid <= 1'b0;
            if (cancel) begin
                scanning <= 1'b0;
            end else if (start) begin
                scanning   <= 1'b1;
                scan_k     <= 4'd0;
                peak_bin   <= 3'd0;
                peak_value <= {BW{1'b0}};
            end else if (scanning) begin
                if (!scan_k[3]) begin
                    if (scan_k == 4'd0 || visited > peak_value) begin
                        peak_bin   <= scan_bin;
                        peak_value <= visited;
                    end
                    scan_k <= scan_k + 4'd1;
                end else begin
                    scanning     <= 1'b0;
                    result_valid <= 1'b1;
                    count        <= total;
                    proximity    <= level;
                    if (level == 3'd0)
                        centroid <= 8'd0;
                    else if (centred)
                        centroid <= 8'b0001_1000;
                    else
                        centroid <= 8'd1 << peak_bin;
                end
            end
        end
    end

endmodule

`default_nettype wire
