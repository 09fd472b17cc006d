// SPDX-License-Identifier: MIT
// frame_buffer: one frame of pixels, written in the camera's clock domain and read in the display's.
//
// Inferred memory with one write port (wr_clk) and one read port (rd_clk) in independent clocks, and a
// registered read (rd_data follows rd_addr by one rd_clk edge). One writer and one reader is what a frame buffer
// needs, and it is the form every target's block RAM takes: DP16KD on ECP5, SB_RAM40_4K on iCE40 (which has no
// second write port), BSRAM on Gowin, block RAM on Xilinx and Cyclone.
//
// PIXELS_PER_WORD = P packs P pixels into one P*BITS-bit word, addressed as frame_address.vh says. Block RAM
// comes in widths of 9 bits and powers of two, so a 12-bit pixel a word wastes part of every block: a 320x240
// RGB444 frame takes 57 DP16KD as 76800 x 12 and exactly its 921,600 bits, 50 blocks, as 25600 x 36 (P = 3).
// A packed word is written once, when its last lane arrives (lanes 0 .. P-2 wait in a register; the frame's last
// pixel also completes its word), and only if all its lanes came in order since its lane 0, as a camera's raster
// writes them. A run of writes that starts or stops mid-word (a cut-short frame, a short line) leaves the words it
// covers only in part as they were: at most P-1 pixels at each end of the run keep their old value, and no pixel is
// ever written anywhere but at its own address.
// The read returns the whole word and the lane's pixel is selected after the block RAM's output register. The
// packed words are kept by word_memory, which lays them out in 9-bit slices of whole blocks.
// Writes at or beyond WIDTH*HEIGHT pixels are dropped, so no address can alias into the frame.
//
// Parameters
//   WIDTH, HEIGHT    frame size in pixels; pixel (x, y) is pixel number y*WIDTH + x.
//   BITS             bits per pixel (12 for RGB444).
//   PIXELS_PER_WORD  pixels a memory word (1: one word per pixel, as the published designs store them).
//   SLICE_WORDS      packed words only: the block RAM's depth in its 9-bit mode, for word_memory's layout.
//
// No reset: memory contents are undefined until written (block RAM has no reset); the read register holds the
// last word read. The count of lanes held starts at zero (an initial value), so a word is only ever completed from
// its lane 0.
`default_nettype none
`include "frame_address.vh"

module frame_buffer #(
    parameter integer WIDTH           = 160,
    parameter integer HEIGHT          = 120,
    parameter integer BITS            = 12,
    parameter integer PIXELS_PER_WORD = 3,
    parameter integer SLICE_WORDS     = 2048,
    localparam integer DEPTH = WIDTH * HEIGHT,
    localparam integer AW    = `FRAME_ADDRESS_BITS(DEPTH, PIXELS_PER_WORD)
) (
    input  wire            wr_clk,
    input  wire            wr_en,
    input  wire [AW-1:0]   wr_addr,
    input  wire [BITS-1:0] wr_data,
    input  wire            rd_clk,
    input  wire [AW-1:0]   rd_addr,
    output wire [BITS-1:0] rd_data
);

    generate
        if (PIXELS_PER_WORD < 1) begin : pixels_per_word_out_of_range
            $error("frame_buffer: PIXELS_PER_WORD must be at least 1");
        end
        if (PIXELS_PER_WORD == 1) begin : pixel_words
            reg [BITS-1:0] memory [0:DEPTH-1];
            reg [BITS-1:0] read;

            always @(posedge wr_clk) begin
                if (wr_en && {{(32 - AW){1'b0}}, wr_addr} < DEPTH) memory[wr_addr] <= wr_data;
            end

            always @(posedge rd_clk) begin
                read <= memory[rd_addr];
            end
            assign rd_data = read;
        end else begin : packed_words
            localparam integer P     = PIXELS_PER_WORD;
            localparam integer LW    = $clog2(P);
            localparam integer WW    = AW - LW;
            localparam integer WORDS = (DEPTH + P - 1) / P;
            localparam integer LAST_WORD_I = WORDS - 1, LAST_LANE_I = (DEPTH - 1) % P, TOP_LANE_I = P - 1;
            localparam [WW-1:0] LAST_WORD = LAST_WORD_I[WW-1:0];
            localparam [LW-1:0] LAST_LANE = LAST_LANE_I[LW-1:0], TOP_LANE = TOP_LANE_I[LW-1:0];

            reg [P*BITS-1:0] held;       // lanes written so far of held_word (the top lane is never held)
            reg [WW-1:0]     held_word;
            reg [LW-1:0]     filled;     // lanes 0 .. filled-1 of held_word came in order
            initial filled = {LW{1'b0}};

            wire [WW-1:0] wr_word = wr_addr[AW-1:LW];
            wire [LW-1:0] wr_lane = wr_addr[LW-1:0];
            wire in_frame = (wr_word < LAST_WORD && wr_lane <= TOP_LANE) || (wr_word == LAST_WORD && wr_lane <= LAST_LANE);
            wire completes = wr_lane == TOP_LANE || (wr_word == LAST_WORD && wr_lane == LAST_LANE);
            wire in_order  = wr_lane == {LW{1'b0}} || (held_word == wr_word && filled == wr_lane);

            reg [P*BITS-1:0] word;  // the held lanes with this write's lane replaced
            integer k;
            always @* begin
                word = held;
                for (k = 0; k < P; k = k + 1) if (wr_lane == k[LW-1:0]) word[k*BITS +: BITS] = wr_data;
            end

            always @(posedge wr_clk) begin
                if (wr_en && in_frame) begin
                    if (completes) begin
                        filled <= {LW{1'b0}};
                    end else begin
                        held      <= word;
                        held_word <= wr_word;
                        filled    <= in_order ? wr_lane + 1'b1 : {LW{1'b0}};
                    end
                end
            end

            wire [P*BITS-1:0] read;
            word_memory #(.WORDS(WORDS), .WIDTH(P * BITS), .SLICE_WORDS(SLICE_WORDS)) words (
                .wr_clk(wr_clk), .wr_en(wr_en && in_frame && completes && in_order), .wr_addr(wr_word),
                .wr_data(word), .rd_clk(rd_clk), .rd_addr(rd_addr[AW-1:LW]), .rd_data(read)
            );
            reg [LW-1:0] read_lane;
            always @(posedge rd_clk) begin
                read_lane <= rd_addr[LW-1:0];
            end

            reg [BITS-1:0] lane_pixel;
            integer j;
            always @* begin
                lane_pixel = read[BITS-1:0];
                for (j = 1; j < P; j = j + 1) if (read_lane == j[LW-1:0]) lane_pixel = read[j*BITS +: BITS];
            end
            assign rd_data = lane_pixel;
        end
    endgenerate

endmodule

`default_nettype wire
