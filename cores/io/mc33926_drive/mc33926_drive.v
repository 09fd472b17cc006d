// SPDX-License-Identifier: MIT
// mc33926_drive: one motor of an MC33926 H-bridge (as on Pololu's carrier: a direction input and a PWM
// input) from a signed command.
//
// The command is in PWM clock counts: |cmd| cycles high of every PERIOD = CLK_HZ / PWM_HZ, so +-PERIOD is
// full speed (larger magnitudes saturate there) and 0 is stopped (PWM low). dir is 1 for cmd >= 0
// ("forward"); which way that turns the wheel is wiring. The MC33926 takes PWM up to 20 kHz, hence PWM_HZ.
// The command is registered and the pwm core samples its duty once per period, so the output never has
// a runt pulse. dir changes with the PWM period whose duty has the new sign, never within a period: a
// reversal cannot drive the rest of a period at the old magnitude the new way.
//
// Parameters: CLK_HZ (frequency of clk), PWM_HZ (PWM frequency: 1 .. 20 kHz, the MC33926's data sheet maximum,
// and at most CLK_HZ / 2), WIDTH (bits of the signed command, at least 2).
// Reset (synchronous): PWM low, dir 1, duty 0.
`default_nettype none

module mc33926_drive #(
    parameter integer CLK_HZ = 12_000_000,
    parameter integer PWM_HZ = 20_000,
    parameter integer WIDTH  = 16,
    localparam integer PERIOD = CLK_HZ / PWM_HZ,
    localparam integer PWMW   = $clog2(PERIOD + 1)
) (
    input  wire                    clk,
    input  wire                    rst,
    input  wire signed [WIDTH-1:0] cmd,
    output reg                     dir,
    output wire                    pwm_out
);

    localparam integer MW = (WIDTH + 1 > PWMW) ? WIDTH + 1 : PWMW;  // holds |cmd| and PERIOD
    localparam [MW-1:0] FULL = PERIOD[MW-1:0];

    generate
        if (PWM_HZ < 1 || PWM_HZ > 20_000 || PERIOD < 2) begin : pwm_out_of_range
            $error("mc33926_drive: PWM_HZ must be 1 .. 20000 and at most CLK_HZ / 2");
        end
        if (WIDTH < 2) begin : width_out_of_range
            $error("mc33926_drive: WIDTH must be at least 2");
        end
    endgenerate

    wire [MW-1:0] magnitude = cmd[WIDTH-1] ? -{{(MW - WIDTH){1'b1}}, cmd} : {{(MW - WIDTH){1'b0}}, cmd};
    reg  [PWMW-1:0] duty;
    reg             forward;          // the sign of duty
    reg             forward_sampled;  // the sign of the duty the modulator sampled for its next period
    wire            period_end;

    always @(posedge clk) begin
        if (rst) begin
            duty            <= {PWMW{1'b0}};
            forward         <= 1'b1;
            forward_sampled <= 1'b1;
            dir             <= 1'b1;
        end else begin
            duty    <= (magnitude > FULL) ? FULL[PWMW-1:0] : magnitude[PWMW-1:0];
            forward <= !cmd[WIDTH-1];
            if (period_end) forward_sampled <= forward;  // with the modulator's sample of duty
            dir <= forward_sampled;                      // and out with its registered output
        end
    end

    pwm #(.WIDTH(PWMW), .PERIOD(PERIOD)) modulator (
        .clk(clk), .rst(rst), .duty(duty), .pwm_out(pwm_out), .period_end(period_end)
    );

endmodule

`default_nettype wire
