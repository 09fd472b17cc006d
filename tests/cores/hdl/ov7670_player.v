// SPDX-License-Identifier: MIT
// ov7670_player: plays a recorded OV7670 bus sequence onto the camera pins, one word {vsync, href, d[7:0]} per
// PCLK, changed after PCLK's falling edge as the sensor changes them. Test-side only: tests/models/ov7670.py
// computes a frame's sequence (the sensor's timing and the faults a test asks for) and writes it to FILE as hex,
// then raises `play` with `length`, the number of words. A Python write per PCLK made the camera benches slow;
// the sequence is the same, pin for pin.
//
// Parameters: DEPTH (the longest sequence, in words), FILE (read from the simulator's working directory).
// No reset: the pins start low and keep the last word between sequences (its blanking).
`default_nettype none

module ov7670_player #(
    parameter integer DEPTH = 1 << 16,
    parameter         FILE  = "ov7670_player.hex",
    localparam integer LW   = $clog2(DEPTH + 1)
) (
    input  wire          pclk,
    input  wire          play,    // seen on a falling edge while idle: read FILE, then play it from the next one
    input  wire [LW-1:0] length,
    output reg           busy = 1'b0,
    output reg           vsync = 1'b0,
    output reg           href = 1'b0,
    output reg  [7:0]    d = 8'd0
);

    reg [9:0]    words [0:DEPTH-1];
    reg [LW-1:0] at = 0;

    always @(negedge pclk) begin
        if (busy) begin
            {vsync, href, d} <= words[at[$clog2(DEPTH)-1:0]];
            at <= at + 1'b1;
            busy <= at + 1'b1 != length;
        end else if (play && length != 0) begin
            if (length > DEPTH) $fatal(1, "ov7670_player: %0d words, DEPTH is %0d", length, DEPTH);
            $readmemh(FILE, words, 0, length - 1'b1);
            at <= 0;
            busy <= 1'b1;
        end
    end

endmodule

`default_nettype wire
