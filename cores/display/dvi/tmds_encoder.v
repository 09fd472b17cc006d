// SPDX-License-Identifier: MIT
// tmds_encoder: one TMDS channel of DVI 1.0 (section 3.2.2, the encoding algorithm): during the data period (de
// high) the 8 data bits become a 10-bit character with few transitions (XOR or XNOR chain, bit 8 says which) and,
// by choosing whether to invert bits 7:0 (bit 9 says so), a running disparity that the algorithm keeps within +-8
// bits (tests/models/tmds.py says why; the DVI bench checks every lane against that bound); during
// the control period (de low) the two control bits become one of the four control tokens and the disparity count
// restarts at zero. q is sent bit 0 first. One clock of latency: q is registered.
//
// Parameters: none (the character size is the standard's).
// Reset (synchronous): the disparity count is zero and q is the control token of c (as a control period).
`default_nettype none

module tmds_encoder (
    input  wire       clk,
    input  wire       rst,
    input  wire       de,
    input  wire [1:0] c,     // {C1, C0}: on channel 0 {VSYNC, HSYNC}, 0 on channels 1 and 2
    input  wire [7:0] d,
    output reg  [9:0] q
);

    function automatic [3:0] ones8(input [7:0] v);
        integer i;
        begin
            ones8 = 4'd0;
            for (i = 0; i < 8; i = i + 1) ones8 = ones8 + {3'd0, v[i]};
        end
    endfunction

    // Transition minimization: XNOR when the data has more than four ones (or four, with bit 0 clear).
    wire [3:0] n1_d = ones8(d);
    wire       use_xnor = (n1_d > 4'd4) || (n1_d == 4'd4 && !d[0]);
    reg  [8:0] q_m;
    integer k;
    always @* begin
        q_m[0] = d[0];
        for (k = 1; k < 8; k = k + 1) q_m[k] = use_xnor ? ~(q_m[k-1] ^ d[k]) : (q_m[k-1] ^ d[k]);
        q_m[8] = !use_xnor;
    end

    // DC balance. cnt is the running disparity (ones minus zeros sent) since the last control period.
    reg signed [4:0] cnt;
    wire signed [4:0] n1_qm = $signed({1'b0, ones8(q_m[7:0])});
    wire signed [4:0] diff = n1_qm - (5'sd8 - n1_qm);  // N1(q_m[7:0]) - N0(q_m[7:0])
    wire signed [4:0] two_qm8 = q_m[8] ? 5'sd2 : 5'sd0;
    wire signed [4:0] two_not_qm8 = q_m[8] ? 5'sd0 : 5'sd2;

    always @(posedge clk) begin
        if (rst || !de) begin
            cnt <= 5'sd0;
            case (c)
                2'b00: q <= 10'b1101010100;
                2'b01: q <= 10'b0010101011;
                2'b10: q <= 10'b0101010100;
                default: q <= 10'b1010101011;
            endcase
        end else if (cnt == 5'sd0 || diff == 5'sd0) begin
            q <= {!q_m[8], q_m[8], q_m[8] ? q_m[7:0] : ~q_m[7:0]};
            cnt <= q_m[8] ? cnt + diff : cnt - diff;
        end else if ((cnt > 5'sd0 && diff > 5'sd0) || (cnt < 5'sd0 && diff < 5'sd0)) begin
            q <= {1'b1, q_m[8], ~q_m[7:0]};
            cnt <= cnt + two_qm8 - diff;
        end else begin
            q <= {1'b0, q_m[8], q_m[7:0]};
            cnt <= cnt - two_not_qm8 + diff;
        end
    end

endmodule

`default_nettype wire
