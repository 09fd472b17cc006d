// SPDX-License-Identifier: MIT
// pwm: pulse-width modulator with an exact 0 % and 100 %.
//
// One PWM period is PERIOD clock cycles. In each period the output is high for
// exactly `duty` cycles (duty >= PERIOD: every cycle, duty == 0: never). `duty` is
// sampled once per period, at its start, so a change never produces a runt pulse.
// period_end is high in the cycle whose clock edge samples `duty`; pwm_out shows the
// sampled duty from the edge after it, so a signal registered on period_end and then
// once more changes together with the output's period (mc33926_drive's direction).
//
// Parameters
//   WIDTH   bits of the period counter and of `duty`.
//   PERIOD  clock cycles per PWM period, 1 .. 2**WIDTH-1. The default makes the
//           largest `duty` (all ones) mean 100 %.
//
// Reset (synchronous, active high): the output is low, the sampled duty is 0, and
// the first period starts on the first cycle after reset is released, with the
// output following one cycle later (the output is registered).
`default_nettype none

module pwm #(
    parameter integer WIDTH  = 8,
    parameter integer PERIOD = (1 << WIDTH) - 1
) (
    input  wire             clk,
    input  wire             rst,
    input  wire [WIDTH-1:0] duty,
    output reg              pwm_out,
    output wire             period_end
);

    // A period the counter cannot hold is refused at elaboration (yosys and Verilator both stop).
    generate
        if (PERIOD < 1 || PERIOD > (1 << WIDTH) - 1) begin : period_out_of_range
            $error("pwm: PERIOD must be 1 .. 2**WIDTH-1");
        end
    endgenerate

    localparam integer LAST = PERIOD - 1;

    reg [WIDTH-1:0] count;
    reg [WIDTH-1:0] duty_sampled;

    wire period_start = (count == LAST[WIDTH-1:0]);
    assign period_end = period_start;

    always @(posedge clk) begin
        if (rst) begin
            count        <= LAST[WIDTH-1:0];  // so the first cycle after reset starts a period
            duty_sampled <= {WIDTH{1'b0}};
            pwm_out      <= 1'b0;
        end else begin
            if (period_start) begin
                count        <= {WIDTH{1'b0}};
                duty_sampled <= duty;
            end else begin
                count <= count + 1'b1;
            end
            pwm_out <= (count < duty_sampled);
        end
    end

endmodule

`default_nettype wire
