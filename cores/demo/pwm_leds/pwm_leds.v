// SPDX-License-Identifier: MIT
// pwm_leds: LEDs that breathe, one PWM channel per LED, each a fixed phase behind
// the previous one. The board-level smoke test of the pwm core.
//
// Parameters
//   CLK_HZ     frequency of clk.
//   LEDS       number of LEDs (1 .. 512).
//   BREATH_MS  milliseconds of one brighten-and-dim cycle.
//
// Reset: a power-on reset holds every channel in reset for the first 8 cycles
// after configuration (registers start at their initial values on ECP5 and iCE40).
`default_nettype none

module pwm_leds #(
    parameter integer CLK_HZ    = 25_000_000,
    parameter integer LEDS      = 8,
    parameter integer BREATH_MS = 2000
) (
    input  wire            clk,
    output wire [LEDS-1:0] led
);

    generate
        if (LEDS < 1 || LEDS > 512) begin : leds_out_of_range
            $error("pwm_leds: LEDS must be 1 .. 512");
        end
    endgenerate

    // The 9-bit phase goes round once per breath: 256 steps up, 256 down.
    localparam integer STEP_CYCLES = (CLK_HZ / 1000) * BREATH_MS / 512;
    localparam integer STEP_W      = $clog2(STEP_CYCLES + 1);
    localparam integer STEP_LAST   = STEP_CYCLES - 1;

    reg [3:0] por_count;
    wire      rst = !por_count[3];

    initial por_count = 4'd0;

    always @(posedge clk) begin
        if (rst) por_count <= por_count + 1'b1;
    end

    reg [STEP_W-1:0] step_count;
    reg [8:0]        phase;

    always @(posedge clk) begin
        if (rst) begin
            step_count <= {STEP_W{1'b0}};
            phase      <= 9'd0;
        end else if (step_count == STEP_LAST[STEP_W-1:0]) begin
            step_count <= {STEP_W{1'b0}};
            phase      <= phase + 1'b1;
        end else begin
            step_count <= step_count + 1'b1;
        end
    end

    genvar i;
    generate
        for (i = 0; i < LEDS; i = i + 1) begin : channel
            localparam integer OFFSET = i * 512 / LEDS;
            wire [8:0] led_phase  = phase + OFFSET[8:0];
            wire [7:0] brightness = led_phase[8] ? ~led_phase[7:0] : led_phase[7:0];
            wire       unused_period_end;  // each LED breathes on its own: no period to follow

            pwm #(
                .WIDTH (8),
                .PERIOD(255)
            ) pwm_channel (
                .clk    (clk),
                .rst    (rst),
                .duty      (brightness),
                .pwm_out   (led[i]),
                .period_end(unused_period_end)
            );
        end
    endgenerate

endmodule

`default_nettype wire
