# dexplan_widgets: everything Qt Widgets and Coin3D.
