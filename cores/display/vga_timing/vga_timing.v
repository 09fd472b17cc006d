// SPDX-License-Identifier: MIT
// vga_timing: the horizontal and vertical timing of a VGA mode, 640x480 at 60 Hz by default.
//
// A line is H_ACTIVE visible pixels, then H_FRONT (front porch), H_SYNC (sync pulse), H_BACK (back porch);
// a frame is V_ACTIVE visible lines, then V_FRONT, V_SYNC, V_BACK lines. The defaults are the standard
// 640x480 mode: 800 x 525 pixel clocks, 25.175 MHz nominal (25 MHz gives 59.5 Hz, which monitors accept),
// both syncs active low (SYNC_LEVEL 0). All outputs are registered.
//   x, y         the visible pixel, valid while active is 1.
//   active       high on visible pixels.
//   frame_start  one pulse with the first visible pixel of a frame (x = 0, y = 0).
//
// Parameters: H_ACTIVE, H_FRONT, H_SYNC, H_BACK, V_ACTIVE, V_FRONT, V_SYNC, V_BACK (each at least 1), SYNC_LEVEL
// (0 or 1).
// Reset (synchronous): the counters restart at the first visible pixel, which follows one clock after
// reset is released; syncs inactive.
`default_nettype none

module vga_timing #(
    parameter integer H_ACTIVE   = 640,
    parameter integer H_FRONT    = 16,
    parameter integer H_SYNC     = 96,
    parameter integer H_BACK     = 48,
    parameter integer V_ACTIVE   = 480,
    parameter integer V_FRONT    = 10,
    parameter integer V_SYNC     = 2,
    parameter integer V_BACK     = 33,
    parameter integer SYNC_LEVEL = 0,
    localparam integer H_TOTAL = H_ACTIVE + H_FRONT + H_SYNC + H_BACK,
    localparam integer V_TOTAL = V_ACTIVE + V_FRONT + V_SYNC + V_BACK,
    localparam integer XW = $clog2(H_TOTAL),
    localparam integer YW = $clog2(V_TOTAL)
) (
    input  wire          clk,
    input  wire          rst,
    output reg  [XW-1:0] x,
    output reg  [YW-1:0] y,
    output reg           active,
    output reg           hsync,
    output reg           vsync,
    output reg           frame_start
);

    generate
        if (SYNC_LEVEL != 0 && SYNC_LEVEL != 1) begin : sync_level_not_a_level
            $error("vga_timing: SYNC_LEVEL is 0 or 1");
        end
        if (H_ACTIVE < 1 || H_FRONT < 1 || H_SYNC < 1 || H_BACK < 1) begin : h_interval_empty
            $error("vga_timing: H_ACTIVE, H_FRONT, H_SYNC and H_BACK must each be at least 1");
        end
        if (V_ACTIVE < 1 || V_FRONT < 1 || V_SYNC < 1 || V_BACK < 1) begin : v_interval_empty
            $error("vga_timing: V_ACTIVE, V_FRONT, V_SYNC and V_BACK must each be at least 1");
        end
    endgenerate

    localparam integer H_LAST_I = H_TOTAL - 1, V_LAST_I = V_TOTAL - 1;
    localparam integer HS_BEGIN_I = H_ACTIVE + H_FRONT, HS_END_I = HS_BEGIN_I + H_SYNC;
    localparam integer VS_BEGIN_I = V_ACTIVE + V_FRONT, VS_END_I = VS_BEGIN_I + V_SYNC;
    localparam [XW-1:0] H_LAST = H_LAST_I[XW-1:0], H_VISIBLE = H_ACTIVE[XW-1:0];
    localparam [XW-1:0] HS_BEGIN = HS_BEGIN_I[XW-1:0], HS_END = HS_END_I[XW-1:0];
    localparam [YW-1:0] V_LAST = V_LAST_I[YW-1:0], V_VISIBLE = V_ACTIVE[YW-1:0];
    localparam [YW-1:0] VS_BEGIN = VS_BEGIN_I[YW-1:0], VS_END = VS_END_I[YW-1:0];
    localparam SYNC_ON = SYNC_LEVEL[0];

    reg [XW-1:0] h;
    reg [YW-1:0] v;

    always @(posedge clk) begin
        if (rst) begin
            h           <= {XW{1'b0}};
            v           <= {YW{1'b0}};
            x           <= {XW{1'b0}};
            y           <= {YW{1'b0}};
            active      <= 1'b0;
            hsync       <= !SYNC_ON;
            vsync       <= !SYNC_ON;
            frame_start <= 1'b0;
        end else begin
            if (h == H_LAST) begin
                h <= {XW{1'b0}};
                v <= (v == V_LAST) ? {YW{1'b0}} : v + 1'b1;
            end else begin
                h <= h + 1'b1;
            end
            x           <= h;
            y           <= v;
            active      <= (h < H_VISIBLE) && (v < V_VISIBLE);
            hsync       <= (h >= HS_BEGIN && h < HS_END) ? SYNC_ON : !SYNC_ON;
            vsync       <= (v >= VS_BEGIN && v < VS_END) ? SYNC_ON : !SYNC_ON;
            frame_start <= (h == {XW{1'b0}}) && (v == {YW{1'b0}});
        end
    end

endmodule

`default_nettype wire
