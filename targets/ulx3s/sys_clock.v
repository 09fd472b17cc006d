// SPDX-License-Identifier: MIT
// sys_clock (ULX3S): the 25 MHz system and pixel clock from the 25 MHz oscillator through the ECP5 PLL
// (EHXPLLL), so the clock the design runs on is a PLL output with a lock signal, like on every other board.
// VCO = 25 MHz * 25 = 625 MHz (in the 400 .. 800 MHz range), CLKOP = VCO / 25 = 25 MHz, fed back from CLKOP;
// CLKOS, the same, is the cameras' XCLK; CLKOS2 = VCO / 5 = 125 MHz, five times the pixel clock and locked to it,
// is the DVI serializer's clock (clk_x5; unused, and removed by synthesis, with the VGA port). Loop filter settings
// as ecppll (Project Trellis) gives them for these frequencies.
`default_nettype none

module sys_clock #(
    parameter integer IN_HZ  = 25_000_000,
    parameter integer OUT_HZ = 25_000_000
) (
    input  wire clk_in,
    output wire clk_sys,
    output wire clk_cam,  // the cameras' XCLK: the system frequency on its own output where the PLL has one
    output wire clk_x5,   // 5 x clk_sys for the DVI serializer (only this board's sys_clock has it)
    output wire locked
);

    generate
        if (IN_HZ != 25_000_000 || OUT_HZ != 25_000_000) begin : unsupported
            initial $fatal(1, "sys_clock (ULX3S): this PLL setting makes 25 MHz from 25 MHz only");
        end
    endgenerate

    (* FREQUENCY_PIN_CLKI = "25", FREQUENCY_PIN_CLKOP = "25", FREQUENCY_PIN_CLKOS = "25", FREQUENCY_PIN_CLKOS2 = "125",
       ICP_CURRENT = "12", LPF_RESISTOR = "8", MFG_ENABLE_FILTEROPAMP = "1", MFG_GMCREF_SEL = "2" *)
    EHXPLLL #(
        .PLLRST_ENA("DISABLED"), .INTFB_WAKE("DISABLED"), .STDBY_ENABLE("DISABLED"), .DPHASE_SOURCE("DISABLED"),
        .OUTDIVIDER_MUXA("DIVA"), .OUTDIVIDER_MUXB("DIVB"), .OUTDIVIDER_MUXC("DIVC"), .OUTDIVIDER_MUXD("DIVD"),
        .CLKI_DIV(1), .CLKOP_ENABLE("ENABLED"), .CLKOP_DIV(25), .CLKOP_CPHASE(24), .CLKOP_FPHASE(0),
        .CLKOS_ENABLE("ENABLED"), .CLKOS_DIV(25), .CLKOS_CPHASE(24), .CLKOS_FPHASE(0),
        .CLKOS2_ENABLE("ENABLED"), .CLKOS2_DIV(5), .CLKOS2_CPHASE(4), .CLKOS2_FPHASE(0),
        .FEEDBK_PATH("CLKOP"), .CLKFB_DIV(1)
    ) pll (
        .RST(1'b0), .STDBY(1'b0), .CLKI(clk_in), .CLKOP(clk_sys), .CLKOS(clk_cam), .CLKOS2(clk_x5), .CLKFB(clk_sys), .CLKINTFB(),
        .PHASESEL0(1'b0), .PHASESEL1(1'b0), .PHASEDIR(1'b1), .PHASESTEP(1'b1), .PHASELOADREG(1'b1),
        .PLLWAKESYNC(1'b0), .ENCLKOP(1'b0), .LOCK(locked)
    );

endmodule

`default_nettype wire
