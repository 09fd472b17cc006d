// SPDX-License-Identifier: MIT
// vga_bench: the vga core reading real frame buffers (buffered_screen), with every pixel clock's output appended
// to a text file while `record` is high, so a test can rebuild whole frames from the pins. The bench makes its pixel
// clock (CLOCK_NS a period) itself, a delay loop Verilator runs without a callback into the test at every edge.
// Test-side only.
`default_nettype none
`include "frame_address.vh"

module vga_bench #(
    parameter integer NCAM       = 3,
    parameter integer WIDTH      = 160,
    parameter integer HEIGHT     = 120,
    parameter integer ZOOM_SHIFT = 0,
    parameter integer BPC        = 4,
    parameter integer PIXELS_PER_WORD = 3,
    parameter integer CLOCK_NS   = 40,
    localparam integer AW = `FRAME_ADDRESS_BITS(WIDTH * HEIGHT, PIXELS_PER_WORD)
) (
    input  wire               rst,
    input  wire [NCAM-1:0]    filtered,
    input  wire [3*NCAM-1:0]  color,
    input  wire [8*NCAM-1:0]  centroid,
    input  wire [3*NCAM-1:0]  proximity,
    input  wire               wr_en,
    input  wire [1:0]         wr_cam,
    input  wire [AW-1:0]      wr_addr,
    input  wire [11:0]        wr_data,
    input  wire               record,
    output wire [BPC-1:0]     vga_r,
    output wire [BPC-1:0]     vga_g,
    output wire [BPC-1:0]     vga_b,
    output wire               hsync,
    output wire               vsync,
    output wire               active
);

    reg clk = 1'b0;
    always #(CLOCK_NS / 2) clk = !clk;

    buffered_screen #(
        .NCAM(NCAM), .WIDTH(WIDTH), .HEIGHT(HEIGHT), .ZOOM_SHIFT(ZOOM_SHIFT), .BPC(BPC),
        .PIXELS_PER_WORD(PIXELS_PER_WORD)
    ) screen (
        .clk(clk), .rst(rst), .filtered(filtered), .color(color), .centroid(centroid), .proximity(proximity),
        .wr_en(wr_en), .wr_cam(wr_cam), .wr_addr(wr_addr), .wr_data(wr_data), .vga_r(vga_r), .vga_g(vga_g),
        .vga_b(vga_b), .hsync(hsync), .vsync(vsync), .active(active)
    );

    integer dump;
    reg [8*256-1:0] dump_name;
    reg recording;
    initial begin
        if (!$value$plusargs("vga_dump=%s", dump_name)) dump_name = "vga_dump.txt";
        dump = $fopen(dump_name, "w");
        recording = 1'b0;
    end
    always @(posedge clk) begin
        recording <= record;
        if (record) $fwrite(dump, "%b %b %0d %0d %0d %b\n", hsync, vsync, vga_r, vga_g, vga_b, active);
        else if (recording) $fflush(dump);
    end

endmodule

`default_nettype wire
