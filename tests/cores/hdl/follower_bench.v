// SPDX-License-Identifier: MIT
// follower_bench: the follower with each camera's pins played by its own word_player (cam0, cam1, cam2, reading
// cam0.hex, ...; each with its own PCLK and play/length/busy ports; the ones beyond FRONT + REAR are not
// connected), so a cocotb camera model can drive each. Test-side only.
`default_nettype none

module follower_bench #(
    parameter integer FRONT       = 1,
    parameter integer REAR        = 0,
    parameter integer SRC_WIDTH   = 128,
    parameter integer SRC_HEIGHT  = 96,
    parameter integer SCALE       = 2,
    parameter integer SCK_HZ      = 2_000_000,
    parameter integer HOLD_FRAMES = 0,
    parameter integer SEARCH_US   = 0,
    parameter integer BUTTON_HZ   = 100,
    parameter integer PLAYER_DEPTH = 2 * (SRC_WIDTH + 144) * (SRC_HEIGHT + 30),  // a frame, data-sheet blanking
    localparam integer LW = $clog2(PLAYER_DEPTH + 1)
) (
    input  wire       clk,
    input  wire [1:0] btn,
    output wire [7:0] led,
    input  wire          cam0_pclk, cam0_play,
    input  wire [LW-1:0] cam0_length,
    output wire          cam0_busy,
    input  wire          cam1_pclk, cam1_play,
    input  wire [LW-1:0] cam1_length,
    output wire          cam1_busy,
    input  wire          cam2_pclk, cam2_play,
    input  wire [LW-1:0] cam2_length,
    output wire          cam2_busy,
    output wire       spi_sck,
    output wire       spi_mosi,
    output wire       spi_cs_n,
    output wire       vga_hs,
    output wire       vga_vs
);

    localparam integer NCAM = FRONT + REAR;
    wire [2:0]  pclk = {cam2_pclk, cam1_pclk, cam0_pclk};
    wire [2:0]  vsync, href;
    wire [23:0] d;

    word_player #(.W(10), .DEPTH(PLAYER_DEPTH), .FILE("cam0.hex")) cam0 (
        .clk(cam0_pclk), .play(cam0_play), .length(cam0_length), .busy(cam0_busy),
        .word({vsync[0], href[0], d[7:0]})
    );
    word_player #(.W(10), .DEPTH(PLAYER_DEPTH), .FILE("cam1.hex")) cam1 (
        .clk(cam1_pclk), .play(cam1_play), .length(cam1_length), .busy(cam1_busy),
        .word({vsync[1], href[1], d[15:8]})
    );
    word_player #(.W(10), .DEPTH(PLAYER_DEPTH), .FILE("cam2.hex")) cam2 (
        .clk(cam2_pclk), .play(cam2_play), .length(cam2_length), .busy(cam2_busy),
        .word({vsync[2], href[2], d[23:16]})
    );
    wire        xclk, sioc, siod;
    wire [11:0] rgb;

    follower #(
        .FRONT(FRONT), .REAR(REAR), .SRC_WIDTH(SRC_WIDTH), .SRC_HEIGHT(SRC_HEIGHT), .SCALE(SCALE),
        .SCK_HZ(SCK_HZ), .HOLD_FRAMES(HOLD_FRAMES), .SEARCH_US(SEARCH_US), .POWERUP_CYCLES(100),
        .BUTTON_HZ(BUTTON_HZ)
    ) robot (
        .clk(clk), .btn(btn), .led(led), .cam_pclk(pclk[NCAM-1:0]), .cam_vsync(vsync[NCAM-1:0]),
        .cam_href(href[NCAM-1:0]), .cam_d(d[8*NCAM-1:0]), .cam_xclk(xclk), .cam_sioc(sioc), .cam_siod(siod),
        .spi_sck(spi_sck), .spi_mosi(spi_mosi), .spi_cs_n(spi_cs_n), .vga_r(rgb[11:8]), .vga_g(rgb[7:4]),
        .vga_b(rgb[3:0]), .vga_hs(vga_hs), .vga_vs(vga_vs)
    );

endmodule

`default_nettype wire
