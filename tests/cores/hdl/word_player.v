// SPDX-License-Identifier: MIT
// word_player: plays a recorded sequence of W-bit words onto a bench's input pins, one word per clock, changed
// after the clock's falling edge, as a sensor or an upstream stage changes them for the rising edge that samples
// them. Test-side only: the bench's Python model computes a whole sequence (an OV7670 frame with its timing and
// faults, tests/models/ov7670.py; a pixel stream with its idle cycles, tb_color_detect), writes it to FILE as hex,
// then raises `play` with `length`, the number of words. A Python write per clock made the benches slow; the
// sequence is the same, pin for pin.
//
// Parameters: W (bits a word), DEPTH (the longest sequence, in words), FILE (read from the simulator's working
// directory). No reset: the word starts zero and keeps the last one played between sequences.
`default_nettype none

module word_player #(
    parameter integer W     = 10,
    parameter integer DEPTH = 1 << 16,
    parameter         FILE  = "word_player.hex",
    localparam integer LW   = $clog2(DEPTH + 1)
) (
    input  wire          clk,
    input  wire          play,    // seen on a falling edge while idle: read FILE, then play it from the next one
    input  wire [LW-1:0] length,
    output reg           busy = 1'b0,
    output reg  [W-1:0]  word = {W{1'b0}}
);

    reg [W-1:0]  words [0:DEPTH-1];
    reg [LW-1:0] at = 0;

    always @(negedge clk) begin
        if (busy) begin
            word <= words[at[$clog2(DEPTH)-1:0]];
            at <= at + 1'b1;
            busy <= at + 1'b1 != length;
        end else if (play && length != 0) begin
            if (length > DEPTH) $fatal(1, "word_player %m: %0d words, DEPTH is %0d", length, DEPTH);
            $readmemh(FILE, words, 0, length - 1'b1);
            at <= 0;
            busy <= 1'b1;
        end
    end

endmodule

`default_nettype wire
