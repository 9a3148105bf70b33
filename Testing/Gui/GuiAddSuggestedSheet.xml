<?xml version="1.0" ?>
<!-- After GuiAddSuggestedSheet.py picked a D4 marker: Add Suggested Sheet on the plugin's toolbar
     inserts the plane the diagnostic suggests (z = 0) before Dual Sheet Intersect; the markers go. -->
<pqevents>
  <pqevent object="pqClientMainWindow/DualSheetMeshingToolbar/actionAddSuggestedSheet" command="activate" arguments="" />
</pqevents>
