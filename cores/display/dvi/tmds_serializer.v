// SPDX-License-Identifier: MIT
// tmds_serializer: a 10-bit character a pixel clock out as BITS_PER_CLOCK bits a fast clock, lowest bit first,
// for a DDR output (BITS_PER_CLOCK = 2: out[0] on the rising edge, then out[1]; the fast clock runs at 5x the pixel
// clock) or a plain one (1: 10x). The fast clock must be a PLL output locked to the pixel clock at exactly
// 10 / BITS_PER_CLOCK times its frequency.
// The pixel clock domain flips a flag with each new character; the fast domain synchronizes the flag (two
// registers), registers its change as `load` (so the shift register's select comes straight from a flip-flop: the
// fast clock's paths are one LUT deep) and loads the held character a clock later: at least three fast clocks
// after it changed and at least one before it changes again, whatever the phase between the clocks. The output
// lags the character by the synchronizer.
//
// Parameters: BITS_PER_CLOCK (1 or 2).
// Reset: none needed: from power-up the shift register holds zeros, and within the first character period after
// the flag's first change every character is sent whole and in order.
`default_nettype none

module tmds_serializer #(
    parameter integer BITS_PER_CLOCK = 2
) (
    input  wire                      clk,        // pixel clock
    input  wire [9:0]                word,       // a character a clk, in the clk domain
    input  wire                      clk_fast,   // 10 / BITS_PER_CLOCK x clk, from the same PLL
    output wire [BITS_PER_CLOCK-1:0] out         // in the clk_fast domain; out[0] goes first
);

    generate
        if (BITS_PER_CLOCK != 1 && BITS_PER_CLOCK != 2) begin : bad_rate
            $error("tmds_serializer: BITS_PER_CLOCK must be 1 or 2");
        end
    endgenerate

    reg [9:0] held;
    reg       flag;
    reg [2:0] flag_sync;  // two synchronizer stages, then the previous value for the change
    reg       load;
    reg [9:0] shift;
    initial begin  // the FPGA's power-up values
        held = 10'd0;
        flag = 1'b0;
        flag_sync = 3'b000;
        load = 1'b0;
        shift = 10'd0;
    end
    always @(posedge clk) begin
        held <= word;
        flag <= !flag;
    end

    always @(posedge clk_fast) begin
        flag_sync <= {flag_sync[1:0], flag};
        load <= flag_sync[2] != flag_sync[1];
        if (load) shift <= held;
        else shift <= {{BITS_PER_CLOCK{1'b0}}, shift[9:BITS_PER_CLOCK]};
    end
    assign out = shift[BITS_PER_CLOCK-1:0];

endmodule

`default_nettype wire
