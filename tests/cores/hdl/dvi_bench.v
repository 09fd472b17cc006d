// SPDX-License-Identifier: MIT
// dvi_bench: the vga core reading real frame buffers (buffered_screen), its picture (4 bits a channel, widened to 8
// by repeating the nibble) and syncs through the dvi core. The bench makes clk_fast (the 5x clock, FAST_NS a period)
// itself, a delay loop Verilator runs without a callback into the test at every edge (twice as fast as a cocotb
// clock); the pixel clock is clk_fast divided by five here, as the PLL's outputs are locked on the board. While
// `record` is high every clk_fast cycle appends the four lanes' two bits, {lane 3 .. lane 0} with each lane's first
// bit low, as two hex digits to the dump file, so the test decodes the serial streams themselves. Test-side only.
`default_nettype none
`include "frame_address.vh"

module dvi_bench #(
    parameter integer NCAM       = 1,
    parameter integer WIDTH      = 80,
    parameter integer HEIGHT     = 60,
    parameter integer ZOOM_SHIFT = 2,
    parameter integer PIXELS_PER_WORD = 3,
    parameter integer FAST_NS    = 8,
    localparam integer AW = `FRAME_ADDRESS_BITS(WIDTH * HEIGHT, PIXELS_PER_WORD)
) (
    output reg                clk,
    input  wire               rst,
    input  wire [NCAM-1:0]    filtered,
    input  wire [3*NCAM-1:0]  color,
    input  wire [8*NCAM-1:0]  centroid,
    input  wire [3*NCAM-1:0]  proximity,
    input  wire               wr_en,
    input  wire [1:0]         wr_cam,
    input  wire [AW-1:0]      wr_addr,
    input  wire [11:0]        wr_data,
    input  wire               record
);

    reg       clk_fast;
    reg [2:0] divide;
    initial begin
        clk_fast = 1'b0;
        divide = 3'd0;
        clk = 1'b0;
    end
    always #(FAST_NS / 2) clk_fast = !clk_fast;
    always @(posedge clk_fast) begin
        divide <= (divide == 3'd4) ? 3'd0 : divide + 3'd1;
        clk <= (divide == 3'd4) || (divide < 3'd2);  // high for the first 3 of the 5 fast clocks
    end

    wire [3:0] r, g, b;
    wire       hsync, vsync, active;
    buffered_screen #(
        .NCAM(NCAM), .WIDTH(WIDTH), .HEIGHT(HEIGHT), .ZOOM_SHIFT(ZOOM_SHIFT), .BPC(4),
        .PIXELS_PER_WORD(PIXELS_PER_WORD)
    ) screen (
        .clk(clk), .rst(rst), .filtered(filtered), .color(color), .centroid(centroid), .proximity(proximity),
        .wr_en(wr_en), .wr_cam(wr_cam), .wr_addr(wr_addr), .wr_data(wr_data), .vga_r(r), .vga_g(g), .vga_b(b),
        .hsync(hsync), .vsync(vsync), .active(active)
    );

    wire [7:0] tmds;
    dvi #(.BITS_PER_CLOCK(2)) link (
        .clk(clk), .rst(rst), .red({r, r}), .green({g, g}), .blue({b, b}), .hsync(hsync), .vsync(vsync),
        .de(active), .clk_fast(clk_fast), .tmds(tmds)
    );

    integer dump;
    reg [8*256-1:0] dump_name;
    reg recording;
    initial begin
        if (!$value$plusargs("dvi_dump=%s", dump_name)) dump_name = "dvi_dump.txt";
        dump = $fopen(dump_name, "w");
        recording = 1'b0;
    end
    always @(posedge clk_fast) begin
        recording <= record;
        if (record) $fwrite(dump, "%02x", tmds);
        else if (recording) $fflush(dump);
    end

endmodule

`default_nettype wire
