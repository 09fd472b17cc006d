// SPDX-License-Identifier: MIT
// follower: the camera-guided robots of "Reconfigurable Computing for Reactive Robotics Using Open-Source
// FPGAs" (docs/algorithms.md, part A), board-neutral: OV7670 camera lines, color detection, the motor law and
// the GoPiGo3 SPI link, an optional rear camera on a pan servo, and the VGA debug screen.
//
//   FRONT = 1  follower_1cam: one fixed camera drives the motors.
//   FRONT = 2  follower_2cam: two fixed cameras side by side, merged (detect_merge2) into one detection.
//   REAR  = 1  tracker_3cam: plus a rear camera on the pan servo, following a second color (servo_pan).
// Camera k's pins are slice k of the cam_* buses; the rear camera is the last. All cameras share XCLK and
// the SCCB bus: they have the same SCCB address and the same register table, so one write configures all.
// The system clock (sys_clock, from the board files: a PLL where the board needs one) is the 25 MHz VGA pixel
// clock; each camera's pclk is its own domain (camera_line). Everything resets from the PLL lock.
//
// Controls (active-high buttons): btn[COLOR_BUTTON] steps the front color (red, green, blue, yellow, cyan,
// magenta, white), btn[VIEW_BUTTON] toggles the filtered view; sampled every 10 ms (BUTTON_HZ), which
// debounces. LEDs: 2:0 the front proximity, 3 an object is seen, 4 the cameras are configured, 7:5 the front
// color. The GoPiGo3's eyes show the front color too (set_led on both eyes).
//
// Parameters: FRONT (1 or 2), REAR (0 or 1), CLK_IN_HZ (board clock), CLK_HZ (system clock made from it),
// SRC_WIDTH, SRC_HEIGHT, SCALE, FORMAT (camera_line), FRONT_COLOR, REAR_COLOR ({r, g, b} masks, not 0), K_MAGN,
// K_STEER, LIMIT, HOLD_FRAMES (motor_ctrl), K_PAN, SERVO_DIRECTION, SEARCH_US (servo_pan), SCK_HZ (gopigo3_spi),
// DISPLAY (0: no screen, 1), BPC, ZOOM_SHIFT (vga), BUTTONS (width of btn), COLOR_BUTTON, VIEW_BUTTON (buttons
// of btn), BUTTON_HZ, POWERUP_CYCLES (before the camera is configured), PROCESSED_FRAME (1: the
// paper's architecture, a second, processed frame buffer per camera that the filtered view shows; 0, the
// library's own: the filtered view is computed at read-out from the one buffer), PIXELS_PER_WORD (frame_buffer's
// packing: by default 1 with the paper's architecture, as the published designs, else 3).
//
// The screen: on the vga_* pins (a VGA PMOD) by default; with the define FOLLOWER_DVI (the fusesoc parameter of
// that name) on gpdi_dp[3:0] instead, as DVI for the board's HDMI connector: the same picture at 8 bits a channel
// (each 4-bit value n sent as nn) through the dvi core, serialized at 5 x the pixel clock (sys_clock's clk_x5) and
// sent by the board's DDR outputs (ddr_out). The define changes the ports, which a parameter cannot; only boards
// whose files have clk_x5 and ddr_out (the ULX3S) take it.
`default_nettype none
`include "frame_address.vh"

module follower #(
    parameter integer FRONT           = 1,
    parameter integer REAR            = 0,
    parameter integer CLK_IN_HZ       = 25_000_000,
    parameter integer CLK_HZ          = 25_000_000,
    parameter integer SRC_WIDTH       = 640,
    parameter integer SRC_HEIGHT      = 480,
    parameter integer SCALE           = 2,
    parameter integer FORMAT          = 1,
    parameter [2:0]   FRONT_COLOR     = 3'b100,
    parameter [2:0]   REAR_COLOR      = 3'b010,
    parameter integer K_MAGN          = 100,
    parameter integer K_STEER         = 25,
    parameter integer LIMIT           = 1000,
    parameter integer HOLD_FRAMES     = 63,
    parameter integer K_PAN           = 8,
    parameter integer SERVO_DIRECTION = 1,
    parameter integer SEARCH_US       = 0,
    parameter integer SCK_HZ          = 500_000,
    parameter integer DISPLAY         = 1,
    parameter integer BPC             = 4,
    parameter integer ZOOM_SHIFT      = 0,
    parameter integer BUTTONS         = 2,
    parameter integer COLOR_BUTTON    = 0,
    parameter integer VIEW_BUTTON     = 1,
    parameter integer BUTTON_HZ       = 100,
    parameter integer POWERUP_CYCLES  = CLK_HZ / 1000,
    parameter integer PROCESSED_FRAME = 0,
    parameter integer PIXELS_PER_WORD = (PROCESSED_FRAME != 0) ? 1 : 3,
    localparam integer NCAM = FRONT + REAR
) (
    input  wire              clk,
    input  wire [BUTTONS-1:0] btn,
    output wire [7:0]        led,
    input  wire [NCAM-1:0]   cam_pclk,
    input  wire [NCAM-1:0]   cam_vsync,
    input  wire [NCAM-1:0]   cam_href,
    input  wire [8*NCAM-1:0] cam_d,
    output wire              cam_xclk,
    output wire              cam_sioc,
    inout  wire              cam_siod,
    output wire              spi_sck,
    output wire              spi_mosi,
    output wire              spi_cs_n,
`ifdef FOLLOWER_DVI
    output wire [3:0]        gpdi_dp   // DVI lanes: 0 blue, 1 green, 2 red, 3 clock
`else
    output wire [BPC-1:0]    vga_r,
    output wire [BPC-1:0]    vga_g,
    output wire [BPC-1:0]    vga_b,
    output wire              vga_hs,
    output wire              vga_vs
`endif
);

    localparam integer WIDTH  = SRC_WIDTH / SCALE;
    localparam integer HEIGHT = SRC_HEIGHT / SCALE;
    localparam integer AW     = `FRAME_ADDRESS_BITS(WIDTH * HEIGHT, PIXELS_PER_WORD);
    localparam integer CW     = $clog2(WIDTH * HEIGHT + 1);
    localparam integer BW     = $clog2(((WIDTH + 7) / 8) * HEIGHT + 1);

    generate
        if (FRONT != 1 && FRONT != 2) begin : front_out_of_range
            $error("follower: FRONT is 1 or 2 (fixed front cameras)");
        end
        if (REAR != 0 && REAR != 1) begin : rear_out_of_range
            $error("follower: REAR is 0 or 1 (a rear camera on the pan servo)");
        end
        if (FRONT_COLOR == 3'b000 || REAR_COLOR == 3'b000) begin : color_selects_nothing
            $error("follower: FRONT_COLOR and REAR_COLOR select at least one channel ({r, g, b})");
        end
        if (DISPLAY != 0 && DISPLAY != 1) begin : display_not_a_flag
            $error("follower: DISPLAY is 0 or 1");
        end
        if (PROCESSED_FRAME != 0 && PROCESSED_FRAME != 1) begin : processed_frame_not_a_flag
            $error("follower: PROCESSED_FRAME is 0 or 1");
        end
        // Each check is of one parameter against those set before it: edalize sets a top's parameters one
        // chparam at a time, in the .core's order, and yosys elaborates every step.
        if (COLOR_BUTTON < 0 || COLOR_BUTTON >= BUTTONS) begin : color_button_out_of_range
            $error("follower: COLOR_BUTTON must be a button of btn, 0 .. BUTTONS-1");
        end
        if (VIEW_BUTTON < 0 || VIEW_BUTTON >= BUTTONS) begin : view_button_out_of_range
            $error("follower: VIEW_BUTTON must be a button of btn, 0 .. BUTTONS-1");
        end
    endgenerate

    // Clocks and resets: the system domain waits for the PLL; each camera domain gets a synchronized copy.
    wire sys_clk, cam_clk, locked;
`ifdef FOLLOWER_DVI
    wire clk_x5;
    sys_clock #(.IN_HZ(CLK_IN_HZ), .OUT_HZ(CLK_HZ)) clocks (
        .clk_in(clk), .clk_sys(sys_clk), .clk_cam(cam_clk), .clk_x5(clk_x5), .locked(locked)
    );
`else
    sys_clock #(.IN_HZ(CLK_IN_HZ), .OUT_HZ(CLK_HZ)) clocks (
        .clk_in(clk), .clk_sys(sys_clk), .clk_cam(cam_clk), .locked(locked)
    );
`endif
    reg [3:0] reset_shift;
    initial reset_shift = 4'hf;  // the FPGA starts in reset, before the PLL is even locked
    always @(posedge sys_clk) reset_shift <= {reset_shift[2:0], !locked};
    wire rst = reset_shift[3];
    assign cam_xclk = cam_clk;

    // The color button's order, as documented: red, green, blue, yellow, cyan, magenta, white, then red again
    // ({red, green, blue} as pixel_pass takes it; a color off the list steps to red).
    function automatic [2:0] next_color(input [2:0] color);
        case (color)
            3'b100:  next_color = 3'b010;
            3'b010:  next_color = 3'b001;
            3'b001:  next_color = 3'b110;
            3'b110:  next_color = 3'b011;
            3'b011:  next_color = 3'b101;
            3'b101:  next_color = 3'b111;
            default: next_color = 3'b100;
        endcase
    endfunction

    // Buttons: sampled at BUTTON_HZ, a press is a low-to-high step between two samples.
    localparam integer TICK = CLK_HZ / BUTTON_HZ;
    localparam integer TW   = $clog2(TICK + 1);
    reg [TW-1:0] tick_count;
    reg [1:0]    btn_meta, btn_now, btn_last;
    reg [2:0]    front_color;
    reg          filtered;
    always @(posedge sys_clk) begin
        if (rst) begin
            tick_count  <= {TW{1'b0}};
            btn_meta    <= 2'b00;
            btn_now     <= 2'b00;
            btn_last    <= 2'b00;
            front_color <= FRONT_COLOR;
            filtered    <= 1'b0;
        end else begin
            btn_meta <= {btn[VIEW_BUTTON], btn[COLOR_BUTTON]};
            tick_count <= (tick_count == TICK[TW-1:0] - 1'b1) ? {TW{1'b0}} : tick_count + 1'b1;
            if (tick_count == {TW{1'b0}}) begin
                btn_now  <= btn_meta;
                btn_last <= btn_now;
                if (btn_now[0] && !btn_last[0]) front_color <= next_color(front_color);
                if (btn_now[1] && !btn_last[1]) filtered <= !filtered;
            end
        end
    end

    // Camera configuration, one bus for all.
    wire configured, sioc_low, siod_low;
    ov7670_config #(.CLK_HZ(CLK_HZ), .POWERUP_CYCLES(POWERUP_CYCLES)) config_all (
        .clk(sys_clk), .rst(rst), .done(configured), .sioc_low(sioc_low), .siod_low(siod_low)
    );
    assign cam_sioc = !sioc_low;  // SIOC is driven by the master alone (no clock stretching on SCCB)
    assign cam_siod = siod_low ? 1'b0 : 1'bz;

    // Camera lines.
    wire [AW-1:0]      rd_addr;
    wire [12*NCAM-1:0] rd_data;
    wire [NCAM-1:0]    result_valid;
    wire [3*NCAM-1:0]  proximity;
    wire [8*NCAM-1:0]  centroid;
    wire [8*BW*NCAM-1:0] histogram;
    wire [8*BW*NCAM-1:0] unused_histogram = histogram;  // only the two-camera merge reads histograms
    wire [3*NCAM-1:0]  colors;

    genvar k;
    generate
        for (k = 0; k < NCAM; k = k + 1) begin : camera
            reg [1:0] pclk_reset;
            initial pclk_reset = 2'b11;
            always @(posedge cam_pclk[k]) pclk_reset <= {pclk_reset[0], rst};
            assign colors[3*k +: 3] = (REAR != 0 && k == NCAM - 1) ? REAR_COLOR : front_color;
            wire [CW-1:0] unused_count;
            camera_line #(
                .FORMAT(FORMAT), .SRC_WIDTH(SRC_WIDTH), .SRC_HEIGHT(SRC_HEIGHT), .SCALE(SCALE),
                .PROCESSED_FRAME(PROCESSED_FRAME), .PIXELS_PER_WORD(PIXELS_PER_WORD)
            ) line (
                .pclk(cam_pclk[k]), .pclk_rst(pclk_reset[1]), .vsync(cam_vsync[k]), .href(cam_href[k]),
                .d(cam_d[8*k +: 8]), .sys_clk(sys_clk), .sys_rst(rst), .color(colors[3*k +: 3]),
                .rd_addr(rd_addr), .show_processed(filtered), .rd_data(rd_data[12*k +: 12]),
                .result_valid(result_valid[k]),
                .count(unused_count), .proximity(proximity[3*k +: 3]), .centroid(centroid[8*k +: 8]),
                .histogram(histogram[8*BW*k +: 8*BW])
            );
        end
    endgenerate

    // The front detection: one camera's, or two merged.
    wire       front_valid;
    wire [2:0] front_proximity;
    wire [7:0] front_centroid;
    generate
        if (FRONT == 2) begin : merged
            wire [CW:0] unused_count;
            wire        unused_timed_out;
            detect_merge2 #(.WIDTH(WIDTH), .HEIGHT(HEIGHT), .TIMEOUT_CYCLES(CLK_HZ / 10)) merge (
                .clk(sys_clk), .rst(rst), .left_valid(result_valid[0]), .left_histogram(histogram[0 +: 8*BW]),
                .right_valid(result_valid[1]), .right_histogram(histogram[8*BW +: 8*BW]),
                .result_valid(front_valid), .count(unused_count), .proximity(front_proximity),
                .centroid(front_centroid), .timed_out(unused_timed_out)
            );
        end else begin : single
            assign front_valid     = result_valid[0];
            assign front_proximity = proximity[2:0];
            assign front_centroid  = centroid[7:0];
        end
    endgenerate

    // Motors, servo, GoPiGo3.
    wire signed [15:0] v_left, v_right;
    wire               unused_speed_valid;
    motor_ctrl #(.K_MAGN(K_MAGN), .K_STEER(K_STEER), .LIMIT(LIMIT), .HOLD_FRAMES(HOLD_FRAMES)) motors (
        .clk(sys_clk), .rst(rst), .result_valid(front_valid), .proximity(front_proximity),
        .centroid(front_centroid), .v_left(v_left), .v_right(v_right), .speed_valid(unused_speed_valid)
    );

    wire [15:0] servo_us;
    generate
        if (REAR != 0) begin : turret
            wire unused_servo_valid;
            servo_pan #(.K_PAN(K_PAN), .DIRECTION(SERVO_DIRECTION), .SEARCH_US(SEARCH_US)) pan (
                .clk(sys_clk), .rst(rst), .result_valid(result_valid[NCAM-1]), .centroid(centroid[8*NCAM-8 +: 8]),
                .servo_us(servo_us), .servo_valid(unused_servo_valid)
            );
        end else begin : no_turret
            assign servo_us = 16'd1500;
        end
    endgenerate

    localparam [5:0] SLOTS = {1'b1, REAR != 0, 2'b00, 2'b11};  // LED, servo, (no powers), both speeds
    wire unused_spi_busy;
    gopigo3_spi #(.CLK_HZ(CLK_HZ), .SCK_HZ(SCK_HZ), .ENABLE(SLOTS)) gopigo3 (
        .clk(sys_clk), .rst(rst), .dps_left(v_left), .dps_right(v_right), .pwm_left(8'd0), .pwm_right(8'd0),
        .servo_us(servo_us), .led(8'h03), .led_red({8{front_color[2]}}), .led_green({8{front_color[1]}}),
        .led_blue({8{front_color[0]}}), .sck(spi_sck), .mosi(spi_mosi), .cs_n(spi_cs_n), .busy(unused_spi_busy)
    );

    // Debug screen.
`ifdef FOLLOWER_DVI
    wire [BPC-1:0] vga_r, vga_g, vga_b;
    wire           vga_hs, vga_vs, vga_de;
`else
    wire           vga_de;
`endif
    generate
        if (DISPLAY != 0) begin : screen
            // With the processed frame the camera lines return the filtered view; without, vga filters at read-out.
            wire [NCAM-1:0] filter_at_readout = (PROCESSED_FRAME != 0) ? {NCAM{1'b0}} : {NCAM{filtered}};
            vga #(
                .NCAM(NCAM), .WIDTH(WIDTH), .HEIGHT(HEIGHT), .PIXELS_PER_WORD(PIXELS_PER_WORD),
                .ZOOM_SHIFT(ZOOM_SHIFT), .BPC(BPC)
            ) display (
                .clk(sys_clk), .rst(rst), .filtered(filter_at_readout), .color(colors), .centroid(centroid),
                .proximity(proximity), .rd_addr(rd_addr), .rd_data(rd_data), .vga_r(vga_r), .vga_g(vga_g),
                .vga_b(vga_b), .hsync(vga_hs), .vsync(vga_vs), .active(vga_de)
            );
        end else begin : no_screen
            assign rd_addr = {AW{1'b0}};
            assign {vga_r, vga_g, vga_b} = {3 * BPC{1'b0}};
            assign {vga_hs, vga_vs, vga_de} = 3'b110;
            wire [12*NCAM-1:0] unused_rd_data = rd_data;
        end
    endgenerate
`ifdef FOLLOWER_DVI
    // The BPC-bit channel widened to 8 bits by repeating it (its top 8 bits), so full scale stays full scale.
    localparam integer REPEAT = (8 + BPC - 1) / BPC;
    localparam integer WIDE = BPC * REPEAT;
    wire [WIDE-1:0] red_wide = {REPEAT{vga_r}}, green_wide = {REPEAT{vga_g}}, blue_wide = {REPEAT{vga_b}};
    wire [7:0] tmds;
    dvi #(.BITS_PER_CLOCK(2)) link (
        .clk(sys_clk), .rst(rst), .red(red_wide[WIDE-1 -: 8]), .green(green_wide[WIDE-1 -: 8]),
        .blue(blue_wide[WIDE-1 -: 8]), .hsync(vga_hs), .vsync(vga_vs), .de(vga_de), .clk_fast(clk_x5),
        .tmds(tmds)
    );
    ddr_out #(.WIDTH(4)) lanes (.clk(clk_x5), .d(tmds), .q(gpdi_dp));
`else
    wire unused_vga_de = vga_de;
`endif

    assign led = {front_color, configured, front_proximity != 3'd0, front_proximity};

endmodule

`default_nettype wire
