{
  "format": "dexplan-hand-profile",
  "version": 1,
  "name": "tiny",
  "urdf": "ok.urdf",
  "planar": false,
  "palm_links": [
    "palm"
  ],
  "fingers": [
    {
      "name": "f",
      "tip_link": "tip",
      "tip_center": [
        0,
        0,
        0.02
      ],
      "tip_radius": 0.01,
      "pad_normal": [
        0,
        1,
        0
      ],
      "contact_angle_deg": 90
    }
  ]
}
