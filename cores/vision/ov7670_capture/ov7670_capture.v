// SPDX-License-Identifier: MIT
// ov7670_capture: OV7670 parallel bus -> pixel stream and frame-buffer addresses, downscaled.
//
// Runs in the camera's PCLK domain: VSYNC, HREF and D are outputs the sensor changes on PCLK's falling
// edge, so sampling them on its rising edge (registered once at the pins) is synchronous and needs no
// synchronizer. Data leave the domain through the dual-clock frame buffer and, for the once-per-frame
// detection results, a pulse-and-hold synchronizer (camera_line); nothing else crosses.
//
// Two bytes make a pixel (the byte phase restarts at every HREF rise):
//   FORMAT 0, RGB565: {R5, G6[5:3]} {G6[2:0], B5} -> R5[4:1], G6[5:2], B5[4:1]
//   FORMAT 1, RGB444 ("xR GB"): {xxxx, R4} {G4, B4}
// The source frame (SRC_WIDTH x SRC_HEIGHT) is reduced by keeping every SCALE-th pixel of every SCALE-th
// line (SCALE 1, 2, 4 or 8: 640x480 -> 320x240, 160x120, 80x60).
//
// Outputs (registered): pix_valid with pix_x, pix_y, pix_rgb {r, g, b}, pix_sof on pixel (0, 0), pix_eof on
// pixel (WIDTH-1, HEIGHT-1), and pix_addr, the pixel's frame-buffer address (pixel pix_y*WIDTH + pix_x in the
// format of frame_address.vh with PIXELS_PER_WORD), counted along the line from the line's first address.
// Robustness: nothing is emitted before the first VSYNC after reset; every VSYNC restarts the frame;
// pixels beyond WIDTH or lines beyond HEIGHT are dropped and the counters saturate, so a frame cut short,
// extra lines, long lines or a missing VSYNC never address outside the frame; the next VSYNC resynchronizes.
// A kept line that ends short (HREF falling early: a glitch, a lost byte, an odd byte count) spoils the frame:
// it gets no pix_eof, so no detection is made from it, and the next VSYNC starts a good one. The lines the
// downscale drops carry no pixel and are not checked (the closed loop's simulation shortens them to two bytes).
//
// Parameters: FORMAT (0 or 1), SRC_WIDTH, SRC_HEIGHT (multiples of SCALE), SCALE (1, 2, 4 or 8), PIXELS_PER_WORD
// (frame_buffer's).
// Reset (synchronous to pclk): waits for a VSYNC; outputs low.
`default_nettype none
`include "frame_address.vh"

module ov7670_capture #(
    parameter integer FORMAT     = 1,
    parameter integer SRC_WIDTH  = 640,
    parameter integer SRC_HEIGHT = 480,
    parameter integer SCALE      = 2,
    parameter integer PIXELS_PER_WORD = 3,
    localparam integer WIDTH  = SRC_WIDTH / SCALE,
    localparam integer HEIGHT = SRC_HEIGHT / SCALE,
    localparam integer SHIFT  = $clog2(SCALE),
    localparam integer XW     = $clog2(WIDTH),
    localparam integer YW     = $clog2(HEIGHT),
    localparam integer AW     = `FRAME_ADDRESS_BITS(WIDTH * HEIGHT, PIXELS_PER_WORD),
    localparam integer SXW    = $clog2(SRC_WIDTH) + 1,   // one spare bit: counters saturate past the frame
    localparam integer SYW    = $clog2(SRC_HEIGHT) + 1
) (
    input  wire          pclk,
    input  wire          rst,
    input  wire          vsync,
    input  wire          href,
    input  wire [7:0]    d,
    output reg           pix_valid,
    output reg [XW-1:0]  pix_x,
    output reg [YW-1:0]  pix_y,
    output reg [11:0]    pix_rgb,
    output reg           pix_sof,
    output reg           pix_eof,
    output reg [AW-1:0]  pix_addr
);

    localparam [SXW-1:0] SX_MAX = {SXW{1'b1}};
    localparam [SYW-1:0] SY_MAX = {SYW{1'b1}};

    generate
        if (FORMAT != 0 && FORMAT != 1) begin : format_out_of_range
            $error("ov7670_capture: FORMAT is 0 (RGB565) or 1 (RGB444)");
        end
        if (SCALE != 1 && SCALE != 2 && SCALE != 4 && SCALE != 8) begin : scale_out_of_range
            $error("ov7670_capture: SCALE is 1, 2, 4 or 8");
        end
        if (SRC_WIDTH < SCALE || SRC_HEIGHT < SCALE ||
            SRC_WIDTH % SCALE != 0 || SRC_HEIGHT % SCALE != 0) begin : source_not_scalable
            $error("ov7670_capture: SRC_WIDTH and SRC_HEIGHT must be multiples of SCALE");
        end
    endgenerate

    reg       vsync_q, href_q, href_prev;
    reg [7:0] d_q;
    always @(posedge pclk) begin
        if (rst) begin
            vsync_q   <= 1'b0;
            href_q    <= 1'b0;
            href_prev <= 1'b0;
            d_q       <= 8'd0;
        end else begin
            vsync_q   <= vsync;
            href_q    <= href;
            href_prev <= href_q;
            d_q       <= d;
        end
    end

    reg           armed;       // a VSYNC has been seen: line and pixel positions are known
    reg           spoiled;     // a line of this frame ended short
    reg           second_byte;
    reg [7:0]     first_byte;
    reg [SXW-1:0] src_x;
    reg [SYW-1:0] src_y;
    reg [AW:0]    row_base;    // address of (0, pix_y) of the current kept line (one spare bit past the frame)
    reg [AW-1:0]  next_addr;   // address of the line's next kept pixel
    wire [AW:0]   next_row;
    wire [AW-1:0] after_next;
    pixel_advance #(.PIXELS_PER_WORD(PIXELS_PER_WORD), .AW(AW + 1), .STEP(WIDTH)) row_step (
        .address(row_base), .advanced(next_row)
    );
    pixel_advance #(.PIXELS_PER_WORD(PIXELS_PER_WORD), .AW(AW), .STEP(1)) pixel_step (
        .address(next_addr), .advanced(after_next)
    );

    wire [SXW-1:0] x_full = src_x >> SHIFT;
    wire [SYW-1:0] y_full = src_y >> SHIFT;
    wire           line_kept = (src_y[SHIFT:0] & SCALE[SHIFT:0] - 1'b1) == 0 && {{(32 - SYW){1'b0}}, y_full} < HEIGHT;
    wire           column_kept = (src_x[SHIFT:0] & SCALE[SHIFT:0] - 1'b1) == 0 && {{(32 - SXW){1'b0}}, x_full} < WIDTH;
    wire [11:0]    rgb = (FORMAT == 0) ? {first_byte[7:4], first_byte[2:0], d_q[7], d_q[4:1]}
                                       : {first_byte[3:0], d_q};

    always @(posedge pclk) begin
        if (rst) begin
            armed       <= 1'b0;
            spoiled     <= 1'b0;
            second_byte <= 1'b0;
            first_byte  <= 8'd0;
            src_x       <= {SXW{1'b0}};
            src_y       <= {SYW{1'b0}};
            row_base    <= {(AW + 1){1'b0}};
            next_addr   <= {AW{1'b0}};
            pix_valid   <= 1'b0;
            pix_x       <= {XW{1'b0}};
            pix_y       <= {YW{1'b0}};
            pix_rgb     <= 12'd0;
            pix_sof     <= 1'b0;
            pix_eof     <= 1'b0;
            pix_addr    <= {AW{1'b0}};
        end else begin
            pix_valid <= 1'b0;
            pix_sof   <= 1'b0;
            pix_eof   <= 1'b0;
            if (vsync_q) begin
                armed       <= 1'b1;
                spoiled     <= 1'b0;
                second_byte <= 1'b0;
                src_x       <= {SXW{1'b0}};
                src_y       <= {SYW{1'b0}};
                row_base    <= {(AW + 1){1'b0}};
            end else if (href_q) begin
                if (!href_prev) begin  // a line starts: its first byte is here
                    second_byte <= 1'b1;
                    first_byte  <= d_q;
                    src_x       <= {SXW{1'b0}};
                    next_addr   <= row_base[AW-1:0];
                end else if (!second_byte) begin
                    second_byte <= 1'b1;
                    first_byte  <= d_q;
                end else begin
                    second_byte <= 1'b0;
                    if (src_x != SX_MAX) src_x <= src_x + 1'b1;
                    if (armed && line_kept && column_kept) begin
                        pix_valid <= 1'b1;
                        pix_x     <= x_full[XW-1:0];
                        pix_y     <= y_full[YW-1:0];
                        pix_rgb   <= rgb;
                        pix_sof   <= (x_full == 0) && (y_full == 0);
                        pix_eof   <= ({{(32 - SXW){1'b0}}, x_full} == WIDTH - 1) &&
                                     ({{(32 - SYW){1'b0}}, y_full} == HEIGHT - 1) && !spoiled;
                        pix_addr  <= next_addr;  // kept pixels of a line are consecutive from x = 0
                        next_addr <= after_next;
                    end
                end
            end else if (href_prev) begin  // a line ends
                if (src_y != SY_MAX) src_y <= src_y + 1'b1;
                if (line_kept && {{(32 - SXW){1'b0}}, src_x} < SRC_WIDTH) spoiled <= 1'b1;
                if (line_kept) row_base <= next_row;
            end
        end
    end

endmodule

`default_nettype wire
