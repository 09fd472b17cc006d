// SPDX-License-Identifier: MIT
// word_memory: WORDS words of WIDTH bits in inferred block RAM, one write port (wr_clk) and one registered read
// port (rd_clk, rd_data follows rd_addr by one edge) in independent clocks, laid out so that every block is full
// and the read multiplexer is narrow.
//
// The first (WORDS / SLICE_WORDS) * SLICE_WORDS words are kept as 9-bit slices, each SLICE_WORDS deep: whole
// 18-Kbit blocks in their 2048 x 9 mode (ECP5 DP16KD, Gowin BSRAM and Xilinx RAMB18 all have it). The rest, less
// than a slice deep, is one memory of full width, which fills its blocks in a wide mode. Left to itself, yosys maps
// a 36-bit memory to 512 x 36 blocks, every one a 36-bit input of the read multiplexer: 25600 x 36 takes the same
// 50 DP16KD either way, with 1163 LUT4 as one memory and 574 as slices; 6400 x 36 takes 13 blocks, 468 against 227
// (yosys 0.70, synth_ecp5, the whole frame_buffer).
//
// Parameters
//   WORDS        words stored.
//   WIDTH        bits a word.
//   SLICE_WORDS  depth of a block in its 9-bit mode (0: one memory of full width).
//
// Writes at or beyond WORDS are dropped. No reset: the contents are undefined until written.
`default_nettype none

module word_memory #(
    parameter integer WORDS       = 25600,
    parameter integer WIDTH       = 36,
    parameter integer SLICE_WORDS = 2048,
    localparam integer AW = $clog2(WORDS)
) (
    input  wire             wr_clk,
    input  wire             wr_en,
    input  wire [AW-1:0]    wr_addr,
    input  wire [WIDTH-1:0] wr_data,
    input  wire             rd_clk,
    input  wire [AW-1:0]    rd_addr,
    output wire [WIDTH-1:0] rd_data
);

    localparam integer BULK   = (SLICE_WORDS > 0) ? (WORDS / SLICE_WORDS) * SLICE_WORDS : 0;
    localparam integer REST   = WORDS - BULK;
    localparam integer SLICES = (WIDTH + 8) / 9;
    localparam integer RW     = (REST > 1) ? $clog2(REST) : 1;
    localparam [AW:0]  BULK_END = BULK[AW:0], WORDS_END = WORDS[AW:0];

    wire             wr_bulk;
    wire [WIDTH-1:0] bulk_data, rest_data;
    genvar s;
    generate
        if (BULK > 0) begin : bulk
            assign wr_bulk = {1'b0, wr_addr} < BULK_END;
            for (s = 0; s < SLICES; s = s + 1) begin : slice
                localparam integer LO = 9 * s;
                localparam integer W  = (WIDTH - LO < 9) ? WIDTH - LO : 9;
                reg [W-1:0] memory [0:BULK-1];
                reg [W-1:0] read;
                always @(posedge wr_clk) begin
                    if (wr_en && wr_bulk) memory[wr_addr] <= wr_data[LO +: W];
                end
                always @(posedge rd_clk) begin
                    read <= memory[rd_addr];
                end
                assign bulk_data[LO +: W] = read;
            end
        end else begin : no_bulk
            assign wr_bulk   = 1'b0;
            assign bulk_data = {WIDTH{1'b0}};
        end

        if (REST > 0) begin : rest
            wire        wr_rest   = !wr_bulk && {1'b0, wr_addr} < WORDS_END;
            // Offsets below REST: the low RW bits of the difference are the difference.
            wire [RW-1:0] wr_offset = wr_addr[RW-1:0] - BULK_END[RW-1:0];
            wire [RW-1:0] rd_offset = rd_addr[RW-1:0] - BULK_END[RW-1:0];
            reg [WIDTH-1:0] memory [0:REST-1];
            reg [WIDTH-1:0] read;
            always @(posedge wr_clk) begin
                if (wr_en && wr_rest) memory[wr_offset] <= wr_data;
            end
            always @(posedge rd_clk) begin
                read <= memory[rd_offset];
            end
            assign rest_data = read;
        end else begin : no_rest
            assign rest_data = {WIDTH{1'b0}};
        end

        if (BULK > 0 && REST > 0) begin : both
            reg read_rest;
            always @(posedge rd_clk) begin
                read_rest <= {1'b0, rd_addr} >= BULK_END;
            end
            assign rd_data = read_rest ? rest_data : bulk_data;
        end else begin : one
            assign rd_data = (BULK > 0) ? bulk_data : rest_data;
        end
    endgenerate

endmodule

`default_nettype wire
