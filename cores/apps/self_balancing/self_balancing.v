// SPDX-License-Identifier: MIT
// self_balancing: the robot of "Control System in Open-Source FPGA for a Self-Balancing Robot"
// (docs/algorithms.md, part B). The tilt angle arrives over a serial line from the IMU's microcontroller
// (angle_rx), a PD law turns it into a signed drive (pd_ctrl), and both MC33926 channels get it as direction +
// PWM (mc33926_drive); the wheels drive the base back under the robot.
//
// Gains and the set point are pd_ctrl's run-time inputs, tied here to parameters: KP and KD with SHIFT fraction
// bits, in PWM counts per hundredth of a degree (and per hundredth per sample for KD); SETPOINT in hundredths of
// a degree, the angle the IMU reports when the robot is upright. The drive saturates at full PWM (the PWM period,
// CLK_HZ / PWM_HZ counts). INVERT_RIGHT flips the right motor's direction for a mirrored mounting.
//
// A speed loop around the tilt loop (beyond the published design, which is the PD law alone: SPEED_LOOP = 0): a
// PD law on the tilt leaves the base's speed free, and the upright robot creeps ever faster until its motors
// saturate and it falls. The wheels follow the drive through the motors' lag, so the drive low-passed over
// 2**SPEED_SHIFT samples is the base's speed, in PWM counts; the set point moves by that speed >>> LEAN_SHIFT
// hundredths of a degree, the same way as the drive: rolling forward, the law drives on a little harder, the base
// gets ahead of the robot, which leans back and is braked by its own PD law.
// LEDs: 0 a sample arrived (toggles), 1 a byte was dropped (toggles), 2 forward, 7:3 the drive's top bits.
// Everything runs on clk; the serial strobes are data (no logic is clocked by them). Power-on reset.
//
// Parameters: CLK_HZ, BAUD, PWM_HZ, KP, KD, SHIFT, SETPOINT, INVERT_RIGHT, SPEED_LOOP (0 or 1), SPEED_SHIFT (1 ..
// 8), LEAN_SHIFT (0 .. 15).
`default_nettype none

module self_balancing #(
    parameter integer CLK_HZ       = 12_000_000,
    parameter integer BAUD         = 115_200,
    parameter integer PWM_HZ       = 20_000,
    parameter integer KP           = 64,
    parameter integer KD           = 256,
    parameter integer SHIFT        = 4,
    parameter integer SETPOINT     = 9000,
    parameter integer INVERT_RIGHT = 0,
    parameter integer SPEED_LOOP   = 1,
    parameter integer SPEED_SHIFT  = 3,
    parameter integer LEAN_SHIFT   = 2
) (
    input  wire       clk,
    input  wire       imu_rx,
    output wire [1:0] motor_dir,
    output wire [1:0] motor_pwm,
    output wire [7:0] led
);

    localparam integer PERIOD = CLK_HZ / PWM_HZ;
    localparam integer GW = 12;
    localparam integer LEAN_MAX = (PERIOD >> LEAN_SHIFT) + 1;

    generate
        if (SPEED_LOOP != 0 && SPEED_LOOP != 1) begin : speed_loop_not_a_flag
            $error("self_balancing %m: SPEED_LOOP is 0 (the PD law alone) or 1, not %0d", SPEED_LOOP);
        end
        if (SPEED_SHIFT < 1 || SPEED_SHIFT > 8) begin : speed_shift_out_of_range
            $error("self_balancing %m: SPEED_SHIFT must be 1 .. 8, not %0d", SPEED_SHIFT);
        end
        if (LEAN_SHIFT < 0 || LEAN_SHIFT > 15) begin : lean_shift_out_of_range
            $error("self_balancing %m: LEAN_SHIFT must be 0 .. 15, not %0d", LEAN_SHIFT);
        end
        if (SETPOINT - LEAN_MAX < 0 || SETPOINT + LEAN_MAX > 65535) begin : setpoint_out_of_range
            $error("self_balancing %m: SETPOINT +- the lean (%0d) must stay in 0 .. 65535", LEAN_MAX);
        end
    endgenerate

    reg [3:0] reset_shift;
    initial reset_shift = 4'hf;
    always @(posedge clk) reset_shift <= {reset_shift[2:0], 1'b0};
    wire rst = reset_shift[3];

    wire [7:0] angle_int;
    wire [6:0] angle_dec;
    wire       angle_valid, dropped;
    angle_rx #(.CLK_HZ(CLK_HZ), .BAUD(BAUD)) angle (
        .clk(clk), .rst(rst), .rx(imu_rx), .angle_int(angle_int), .angle_dec(angle_dec),
        .angle_valid(angle_valid), .dropped(dropped)
    );

    wire signed [15:0] drive;
    wire               drive_valid;
    reg  [15:0]        setpoint;
    pd_ctrl #(.GW(GW), .SHIFT(SHIFT), .OW(16), .LIMIT(PERIOD)) law (
        .clk(clk), .rst(rst), .angle_int(angle_int), .angle_dec(angle_dec), .angle_valid(angle_valid),
        .setpoint(setpoint), .kp(KP[GW-1:0]), .kd(KD[GW-1:0]), .u(drive), .u_valid(drive_valid)
    );

    // The speed estimate: an exponential average of the drive, kept with SPEED_SHIFT fraction bits.
    localparam integer AW = 16 + SPEED_SHIFT;
    reg signed [AW-1:0] speed_sum;
    wire signed [15:0]  speed = speed_sum[AW-1:SPEED_SHIFT];
    always @(posedge clk) begin
        if (rst) speed_sum <= {AW{1'b0}};
        else if (drive_valid) speed_sum <= speed_sum + {{SPEED_SHIFT{drive[15]}}, drive} - {{SPEED_SHIFT{speed[15]}}, speed};
    end
    wire signed [15:0] lean = (SPEED_LOOP != 0) ? (speed >>> LEAN_SHIFT) : 16'sd0;
    // Registered: the set point moves once a sample, so the sum stays out of the PD law's own paths.
    always @(posedge clk) begin
        if (rst) setpoint <= SETPOINT[15:0];
        else setpoint <= SETPOINT[15:0] + lean;
    end

    wire right_dir;
    mc33926_drive #(.CLK_HZ(CLK_HZ), .PWM_HZ(PWM_HZ), .WIDTH(16)) left (
        .clk(clk), .rst(rst), .cmd(drive), .dir(motor_dir[0]), .pwm_out(motor_pwm[0])
    );
    mc33926_drive #(.CLK_HZ(CLK_HZ), .PWM_HZ(PWM_HZ), .WIDTH(16)) right (
        .clk(clk), .rst(rst), .cmd(drive), .dir(right_dir), .pwm_out(motor_pwm[1])
    );
    assign motor_dir[1] = (INVERT_RIGHT != 0) ? !right_dir : right_dir;

    reg sample_toggle, drop_toggle;
    always @(posedge clk) begin
        if (rst) begin
            sample_toggle <= 1'b0;
            drop_toggle   <= 1'b0;
        end else begin
            if (angle_valid) sample_toggle <= !sample_toggle;
            if (dropped) drop_toggle <= !drop_toggle;
        end
    end
    wire [15:0] magnitude = drive[15] ? -drive : drive;
    wire [10:0] unused_magnitude = magnitude[10:0];
    assign led = {magnitude[15:11], !drive[15], drop_toggle, sample_toggle};

endmodule

`default_nettype wire
