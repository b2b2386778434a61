format_version: 1
name: x
