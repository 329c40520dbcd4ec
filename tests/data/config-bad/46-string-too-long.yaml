# schema: controller
# expect: 4:7: controller.name: string longer than 63 characters
type: pid
name: xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx
