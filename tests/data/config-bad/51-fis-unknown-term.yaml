# schema: controller
# expect: 7:16: controller.fpdc.heading.rules.P: unknown output term 'XL' (terms: BN N SN ZE SP P BP)
type: fpdc
name: x
fpdc:
  heading: {error_range_deg: 40, rate_range_deg_s: 5, output_range_deg: 20,
    rules: {P: "XL P SP ZE SN N BN", Z: "BP P SP ZE SN N BN", N: "BP P SP ZE SN N BN"}}
