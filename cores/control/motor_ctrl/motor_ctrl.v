// SPDX-License-Identifier: MIT
// motor_ctrl: the follower's proportional law, per frame, for a differential drive.
//
//   v_left  = K_MAGN * (5 - proximity) + K_STEER * c     when proximity > 0, else 0
//   v_right = K_MAGN * (5 - proximity) - K_STEER * c
// c is centroid_offset's signed offset (-7 leftmost bin .. +7 rightmost, 0 centred), so a far object means
// fast forward, proximity 5 stop, 6 and 7 backwards, and an object to the right makes the left wheel faster
// (the robot turns toward it). Both speeds saturate to -LIMIT .. +LIMIT, in degrees per second for the
// GoPiGo3 (its SPI command carries 2 * dps in 16 bits, so LIMIT <= 16383).
//
// When the object is lost (proximity 0), the last detection (proximity and centroid) is used again for up to
// HOLD_FRAMES frames, then the robot stops; HOLD_FRAMES = 0 stops at once. A held detection bridges frames
// where the object is briefly hidden, as the published follower's 63-frame timeout did.
//
// Parameters
//   K_MAGN, K_STEER  gains in dps per proximity step and per unit of c (signed integers).
//   LIMIT            speed limit in dps, 0 < LIMIT < 2**(VW-1).
//   HOLD_FRAMES      frames a lost object's last detection is held, 0 .. 255.
//   VW               bits of the signed speeds.
// Timing: speed_valid pulses with new speeds on the 2nd clock edge after the one that samples result_valid;
// the speeds hold until the next. Reset (synchronous): speeds 0, nothing held.
`default_nettype none

module motor_ctrl #(
    parameter integer K_MAGN      = 100,
    parameter integer K_STEER     = 25,
    parameter integer LIMIT       = 1000,
    parameter integer HOLD_FRAMES = 0,
    parameter integer VW          = 16
) (
    input  wire                 clk,
    input  wire                 rst,
    input  wire                 result_valid,
    input  wire [2:0]           proximity,
    input  wire [7:0]           centroid,
    output reg  signed [VW-1:0] v_left,
    output reg  signed [VW-1:0] v_right,
    output reg                  speed_valid
);

    generate
        if (LIMIT < 1 || LIMIT >= (1 << (VW - 1)) || LIMIT > 16383) begin : limit_out_of_range
            $error("motor_ctrl: LIMIT must be 1 .. 2**(VW-1)-1 and at most 16383 (2 * dps in 16 bits)");
        end
        if (HOLD_FRAMES < 0 || HOLD_FRAMES > 255) begin : hold_out_of_range
            $error("motor_ctrl: HOLD_FRAMES must be 0 .. 255");
        end
    endgenerate

    localparam integer LAW_WIDTH = VW + 6;  // wide enough for K * 7 and their sum without overflow
    localparam signed [LAW_WIDTH-1:0] GAIN_MAGN = K_MAGN[LAW_WIDTH-1:0];
    localparam signed [LAW_WIDTH-1:0] GAIN_STEER = K_STEER[LAW_WIDTH-1:0];
    localparam signed [LAW_WIDTH-1:0] MAX = LIMIT[LAW_WIDTH-1:0];

    // Stage 1: the detection to act on (the new one, a held one, or none), and the law's two products, registered:
    // a product (a DSP block on ECP5) and the sum and saturation after it would not fit one 20 ns clock.
    reg [2:0] held_proximity;
    reg [7:0] held_centroid;
    reg [7:0] lost_frames;
    reg       use_valid, use_stop;
    reg signed [LAW_WIDTH-1:0] use_magnitude, use_steering;
    wire      may_hold = (HOLD_FRAMES != 0) && (lost_frames != HOLD_FRAMES[7:0]);
    wire      seen = proximity != 3'd0;
    wire [2:0] pick_proximity = seen ? proximity : (may_hold ? held_proximity : 3'd0);
    wire [7:0] pick_centroid  = seen ? centroid : (may_hold ? held_centroid : 8'd0);

    wire signed [4:0] offset;
    centroid_offset to_offset (.centroid(pick_centroid), .offset(offset));
    wire signed [LAW_WIDTH-1:0] distance = {{(LAW_WIDTH - 4){1'b0}}, 4'd5}
                                           - {{(LAW_WIDTH - 3){1'b0}}, pick_proximity};
    wire signed [LAW_WIDTH-1:0] magnitude = GAIN_MAGN * distance;
    wire signed [LAW_WIDTH-1:0] steering = GAIN_STEER * {{(LAW_WIDTH - 5){offset[4]}}, offset};

    always @(posedge clk) begin
        if (rst) begin
            held_proximity <= 3'd0;
            held_centroid  <= 8'd0;
            lost_frames    <= 8'd0;
            use_valid      <= 1'b0;
            use_stop       <= 1'b1;
            use_magnitude  <= {LAW_WIDTH{1'b0}};
            use_steering   <= {LAW_WIDTH{1'b0}};
        end else begin
            use_valid <= result_valid;
            if (result_valid) begin
                use_stop      <= pick_proximity == 3'd0;
                use_magnitude <= magnitude;
                use_steering  <= steering;
                if (seen) begin
                    held_proximity <= proximity;
                    held_centroid  <= centroid;
                    lost_frames    <= 8'd0;
                end else if (may_hold) begin
                    lost_frames <= lost_frames + 8'd1;
                end
            end
        end
    end

    // Stage 2: the sums and the saturation.
    wire signed [LAW_WIDTH-1:0] left_raw = use_magnitude + use_steering;
    wire signed [LAW_WIDTH-1:0] right_raw = use_magnitude - use_steering;

    function automatic signed [VW-1:0] saturate(input signed [LAW_WIDTH-1:0] speed);
        if (speed > MAX) saturate = MAX[VW-1:0];
        else if (speed < -MAX) saturate = -MAX[VW-1:0];
        else saturate = speed[VW-1:0];
    endfunction

    always @(posedge clk) begin
        if (rst) begin
            v_left      <= {VW{1'b0}};
            v_right     <= {VW{1'b0}};
            speed_valid <= 1'b0;
        end else begin
            speed_valid <= use_valid;
            if (use_valid) begin
                v_left  <= use_stop ? {VW{1'b0}} : saturate(left_raw);
                v_right <= use_stop ? {VW{1'b0}} : saturate(right_raw);
            end
        end
    end

endmodule

`default_nettype wire
