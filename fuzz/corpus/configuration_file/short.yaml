sections_deg: [1, 2]
