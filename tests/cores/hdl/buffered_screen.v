// SPDX-License-Identifier: MIT
// buffered_screen: the vga core reading real frame buffers (the library's frame_buffer, written by the test
// through their write ports), the part the VGA and DVI benches share. Test-side only.
`default_nettype none
`include "frame_address.vh"

module buffered_screen #(
    parameter integer NCAM       = 3,
    parameter integer WIDTH      = 160,
    parameter integer HEIGHT     = 120,
    parameter integer ZOOM_SHIFT = 0,
    parameter integer BPC        = 4,
    parameter integer PIXELS_PER_WORD = 3,
    localparam integer AW = `FRAME_ADDRESS_BITS(WIDTH * HEIGHT, PIXELS_PER_WORD)
) (
    input  wire               clk,
    input  wire               rst,
    input  wire [NCAM-1:0]    filtered,
    input  wire [3*NCAM-1:0]  color,
    input  wire [8*NCAM-1:0]  centroid,
    input  wire [3*NCAM-1:0]  proximity,
    input  wire               wr_en,
    input  wire [1:0]         wr_cam,
    input  wire [AW-1:0]      wr_addr,
    input  wire [11:0]        wr_data,
    output wire [BPC-1:0]     vga_r,
    output wire [BPC-1:0]     vga_g,
    output wire [BPC-1:0]     vga_b,
    output wire               hsync,
    output wire               vsync,
    output wire               active
);

    wire [AW-1:0]      rd_addr;
    wire [12*NCAM-1:0] rd_data;

    genvar k;
    generate
        for (k = 0; k < NCAM; k = k + 1) begin : camera
            frame_buffer #(.WIDTH(WIDTH), .HEIGHT(HEIGHT), .BITS(12), .PIXELS_PER_WORD(PIXELS_PER_WORD)) buffer (
                .wr_clk(clk), .wr_en(wr_en && wr_cam == k), .wr_addr(wr_addr), .wr_data(wr_data),
                .rd_clk(clk), .rd_addr(rd_addr), .rd_data(rd_data[12*k +: 12])
            );
        end
    endgenerate

    vga #(
        .NCAM(NCAM), .WIDTH(WIDTH), .HEIGHT(HEIGHT), .PIXELS_PER_WORD(PIXELS_PER_WORD), .ZOOM_SHIFT(ZOOM_SHIFT),
        .BPC(BPC)
    ) display (
        .clk(clk), .rst(rst), .filtered(filtered), .color(color), .centroid(centroid), .proximity(proximity),
        .rd_addr(rd_addr), .rd_data(rd_data), .vga_r(vga_r), .vga_g(vga_g), .vga_b(vga_b),
        .hsync(hsync), .vsync(vsync), .active(active)
    );

endmodule

`default_nettype wire
