# placeholder: filled by the external-trajectory work
