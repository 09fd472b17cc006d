// SPDX-License-Identifier: MIT
// pd_ctrl: the self-balancing robot's PD law, one output per new angle sample.
//
//   angle = angle_int * 100 + angle_dec           (hundredths of a degree, 0 .. 25600)
//   e     = setpoint - angle                      (setpoint in hundredths too)
//   u     = saturate((kp * e + kd * (e - e_prev)) >>> SHIFT, -LIMIT .. +LIMIT)
// where e_prev is the error of the previous sample (the first sample after reset has no D term) and >>> is
// an arithmetic shift (rounds toward minus infinity), so kp and kd are fixed-point gains with SHIFT fraction
// bits. kp, kd and setpoint are run-time inputs, sampled with each angle.
//
// One shift-and-add multiplier computes both products, GW cycles each: u_valid pulses 2 * GW + 4 clock edges
// after the one that samples angle_valid. Samples arrive at most every few hundred cycles (two serial
// bytes); a sample arriving during a computation restarts it with the new angle, so the output always
// belongs to the latest sample. Everything runs on clk: the sample strobe is data, never a clock.
//
// Parameters: GW (bits of the signed gains), SHIFT (fraction bits of the gains), OW (bits of the signed
// output), LIMIT (output saturation, 0 < LIMIT < 2**(OW-1)).
// Reset (synchronous): output 0, no previous error.
`default_nettype none

module pd_ctrl #(
    parameter integer GW    = 12,
    parameter integer SHIFT = 4,
    parameter integer OW    = 16,
    parameter integer LIMIT = (1 << (OW - 1)) - 1
) (
    input  wire                 clk,
    input  wire                 rst,
    input  wire [7:0]           angle_int,
    input  wire [6:0]           angle_dec,
    input  wire                 angle_valid,
    input  wire [15:0]          setpoint,
    input  wire signed [GW-1:0] kp,
    input  wire signed [GW-1:0] kd,
    output reg  signed [OW-1:0] u,
    output reg                  u_valid
);

    generate
        if (LIMIT < 1 || LIMIT >= (1 << (OW - 1))) begin : limit_out_of_range
            $error("pd_ctrl: LIMIT must be 1 .. 2**(OW-1)-1");
        end
    endgenerate

    localparam integer EW        = 19;       // e - e_prev: -(65535 + 25600) .. 65535 + 25600
    localparam integer PW        = EW + GW;  // one product
    localparam integer SUM_WIDTH = PW + 1;   // their sum
    localparam integer CNTW      = $clog2(GW + 1);
    localparam signed [SUM_WIDTH-1:0] MAX = LIMIT[SUM_WIDTH-1:0];
    localparam [1:0] IDLE = 2'd0, ERROR = 2'd1, MULTIPLY = 2'd2, OUTPUT = 2'd3;

    // The sample and the gains it is computed with.
    reg [15:0]          angle;
    reg [15:0]          target;
    reg signed [GW-1:0] gain_p, gain_d;
    reg signed [EW-1:0] error, error_prev;
    reg                 have_prev;
    wire signed [EW-1:0] error_now = $signed({3'b000, target}) - $signed({3'b000, angle});
    wire signed [EW-1:0] error_change = error - error_prev;

    wire [15:0] angle_now = {1'b0, angle_int, 7'd0} - {3'd0, angle_int, 5'd0} + {6'd0, angle_int, 2'd0}
                            + {9'd0, angle_dec};  // int * (128 - 32 + 4)

    // The shared multiplier: product = multiplicand * (negative ? -magnitude : magnitude).
    reg [1:0]           state;
    reg                 second;  // 0: kp * e, 1: kd * (e - e_prev)
    reg [CNTW-1:0]      steps;
    reg signed [PW-1:0] multiplicand, product;
    // Accumulates the products: kp * e while kd's is made, then their sum, which the saturation reads from a
    // flip-flop rather than through the adder.
    reg signed [SUM_WIDTH-1:0] p_term;
    reg [GW-1:0]        magnitude;
    reg                 negative;

    function automatic [GW-1:0] abs_gain(input signed [GW-1:0] gain);
        abs_gain = gain[GW-1] ? -gain : gain;
    endfunction

    wire signed [PW-1:0] signed_product = negative ? -product : product;
    wire signed [SUM_WIDTH-1:0] sum = p_term + {signed_product[PW-1], signed_product};
    wire signed [SUM_WIDTH-1:0] scaled = p_term >>> SHIFT;

    always @(posedge clk) begin
        if (rst) begin
            angle        <= 16'd0;
            target       <= 16'd0;
            gain_p       <= {GW{1'b0}};
            gain_d       <= {GW{1'b0}};
            error        <= {EW{1'b0}};
            error_prev   <= {EW{1'b0}};
            have_prev    <= 1'b0;
            state        <= IDLE;
            second       <= 1'b0;
            steps        <= {CNTW{1'b0}};
            multiplicand <= {PW{1'b0}};
            product      <= {PW{1'b0}};
            p_term       <= {SUM_WIDTH{1'b0}};
            magnitude    <= {GW{1'b0}};
            negative     <= 1'b0;
            u            <= {OW{1'b0}};
            u_valid      <= 1'b0;
        end else begin
            u_valid <= 1'b0;
            if (angle_valid) begin
                angle  <= angle_now;
                target <= setpoint;
                gain_p <= kp;
                gain_d <= kd;
                state  <= ERROR;
            end else begin
                case (state)
                    ERROR: begin
                        error        <= error_now;
                        multiplicand <= {{GW{error_now[EW-1]}}, error_now};
                        magnitude    <= abs_gain(gain_p);
                        negative     <= gain_p[GW-1];
                        product      <= {PW{1'b0}};
                        p_term       <= {SUM_WIDTH{1'b0}};
                        steps        <= GW[CNTW-1:0];
                        second       <= 1'b0;
                        state        <= MULTIPLY;
                    end
                    MULTIPLY:
                        if (steps != 0) begin
                            if (magnitude[0]) product <= product + multiplicand;
                            multiplicand <= multiplicand <<< 1;
                            magnitude    <= magnitude >> 1;
                            steps        <= steps - 1'b1;
                        end else if (!second) begin
                            p_term       <= sum;
                            multiplicand <= have_prev ? {{GW{error_change[EW-1]}}, error_change} : {PW{1'b0}};
                            magnitude    <= abs_gain(gain_d);
                            negative     <= gain_d[GW-1];
                            product      <= {PW{1'b0}};
                            steps        <= GW[CNTW-1:0];
                            second       <= 1'b1;
                        end else begin
                            p_term <= sum;
                            state  <= OUTPUT;
                        end
                    OUTPUT: begin
                        if (scaled > MAX) u <= MAX[OW-1:0];
                        else if (scaled < -MAX) u <= -MAX[OW-1:0];
                        else u <= scaled[OW-1:0];
                        u_valid    <= 1'b1;
                        error_prev <= error;
                        have_prev  <= 1'b1;
                        state      <= IDLE;
                    end
                    default: ;
                endcase
            end
        end
    end

endmodule

`default_nettype wire
