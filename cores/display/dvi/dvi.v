// SPDX-License-Identifier: MIT
// dvi: a DVI 1.0 (single link) transmitter's logic: the picture, syncs and data enable of one pixel clock become
// the three TMDS data lanes (tmds_encoder: lane 0 blue with {VSYNC, HSYNC} as its control bits, lane 1 green,
// lane 2 red) and the clock lane (the character 0000011111, one pixel clock period), each serialized
// (tmds_serializer) BITS_PER_CLOCK bits a clk_fast clock, lowest bit first, for the board's output registers
// (targets/<board>: DDR output primitives for 2). During blanking (de low) the lanes carry control tokens, as the
// standard's control period. The syncs are sent at the level they come in: 640x480 has negative syncs.
//
// tmds[BITS_PER_CLOCK*k +: BITS_PER_CLOCK] is lane k (0 blue, 1 green, 2 red, 3 clock), in the clk_fast domain.
// Parameters: BITS_PER_CLOCK (2: clk_fast = 5 x clk, for DDR outputs; 1: 10 x clk).
// Reset (synchronous, clk domain): the encoders send the control token of the syncs given and restart their
// disparity counts; the clock lane never stops.
`default_nettype none

module dvi #(
    parameter integer BITS_PER_CLOCK = 2
) (
    input  wire                        clk,
    input  wire                        rst,
    input  wire [7:0]                  red,
    input  wire [7:0]                  green,
    input  wire [7:0]                  blue,
    input  wire                        hsync,
    input  wire                        vsync,
    input  wire                        de,
    input  wire                        clk_fast,
    output wire [4*BITS_PER_CLOCK-1:0] tmds
);

    wire [9:0] character [0:3];
    tmds_encoder lane0 (.clk(clk), .rst(rst), .de(de), .c({vsync, hsync}), .d(blue),  .q(character[0]));
    tmds_encoder lane1 (.clk(clk), .rst(rst), .de(de), .c(2'b00),          .d(green), .q(character[1]));
    tmds_encoder lane2 (.clk(clk), .rst(rst), .de(de), .c(2'b00),          .d(red),   .q(character[2]));
    assign character[3] = 10'b0000011111;

    genvar k;
    generate
        for (k = 0; k < 4; k = k + 1) begin : lane
            tmds_serializer #(.BITS_PER_CLOCK(BITS_PER_CLOCK)) serializer (
                .clk(clk), .word(character[k]), .clk_fast(clk_fast), .out(tmds[BITS_PER_CLOCK*k +: BITS_PER_CLOCK])
            );
        end
    endgenerate

endmodule

`default_nettype wire
